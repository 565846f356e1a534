// Smoke test of the installed bladerow package through the public API: one coefficient set,
// then the dense eigen-analysis of a small mistuned row (which links the private LAPACK).
// Exit status 0 iff l_hh is finite and the row has its 2N eigenvalues, all finite.
#include <bladerow/aero/whitehead.hpp>
#include <bladerow/solvers/eigen_solve.hpp>
#include <bladerow/structure/blade_row.hpp>
#include <bladerow/version.hpp>

#include <cmath>
#include <complex>
#include <cstdio>

int main() {
  bladerow::CascadeGeometry geometry;
  geometry.gap_chord = 1.0;
  geometry.stagger = 0.0;
  const double k = 0.5, beta = 0.0, elastic_axis = 0.0;

  const bladerow::AeroCoefficients c =
      bladerow::cascade_coefficients(geometry, k, beta, elastic_axis);
  const std::complex<double> l_hh = c.l_hh();
  std::printf("bladerow %s: s/c=1, stagger=0, k=0.5, beta=0, a=0: l_hh = %.17g %+.17gi\n",
              bladerow::version().c_str(), l_hh.real(), l_hh.imag());
  if (!std::isfinite(l_hh.real()) || !std::isfinite(l_hh.imag())) {
    std::fprintf(stderr, "bladerow_consumer: l_hh is not finite\n");
    return 1;
  }

  const int blades = 4;
  bladerow::BladeProperties blade;
  blade.mu = 100.0;
  blade.omega_h = 0.5;
  bladerow::BladeRow row = bladerow::make_tuned_row(blades, blade, bladerow::DofModel::Coupled);
  row.blades[1].omega_alpha = 1.02;  // one mistuned blade
  bladerow::AeroTable table;
  table.elastic_axis = elastic_axis;
  table.per_r = bladerow::cascade_coefficients_all(geometry, k, blades, elastic_axis);
  const bladerow::EigenResult modes = bladerow::eigen_physical(row, table);
  std::printf("eigen_physical, N = %d coupled: %zu eigenvalues, least stable gamma = %.6g %+.6gi\n",
              blades, modes.modes.size(), modes.modes.front().gamma.real(),
              modes.modes.front().gamma.imag());
  if (modes.modes.size() != static_cast<std::size_t>(2 * blades)) {
    std::fprintf(stderr, "bladerow_consumer: expected %d eigenvalues\n", 2 * blades);
    return 1;
  }
  for (const bladerow::Eigenmode& m : modes.modes) {
    if (!std::isfinite(m.gamma.real()) || !std::isfinite(m.gamma.imag())) {
      std::fprintf(stderr, "bladerow_consumer: a non-finite eigenvalue\n");
      return 1;
    }
  }
  return 0;
}
