// Smoke test of the installed bladerow package: one coefficient set through the public API.
// Exit status 0 iff l_hh is finite.
#include <bladerow/aero/whitehead.hpp>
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
  return 0;
}
