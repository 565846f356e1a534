#include "bladerow/fast/schur_sweep.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/solvers/complex_frequency.hpp"
#include "fast/wave_output.hpp"
#include "linalg/complex_schur.hpp"
#include "linalg/dense_product.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

using cd = std::complex<double>;

SchurSweep::SchurSweep(const BladeRow& row, const AeroTable& table)
    : blades_(row.size()), dof_(row.dof), model_(row, table) {
  // H = K^{-1} Z(0) = K^{-1}(M + A_phys).
  Eigen::MatrixXcd h = model_.to_dense(0.0);
  const int d = model_.dofs();
  for (Eigen::Index i = 0; i < h.rows(); ++i) {
    h.row(i) /= model_.blade(static_cast<int>(i / d)).stiffness(i % d);
  }
  h_norm_ = h.cwiseAbs().colwise().sum().maxCoeff();
  detail::ComplexSchurForm schur = detail::complex_schur(h);
  t_ = std::move(schur.t);
  u_ = std::move(schur.u);
}

namespace {
// Frequencies per chunk of the sweep: the chunk's Y and X (N d x 64) stay in cache and below
// malloc's mmap threshold at N d ~ 100, so no page faults per sweep.
constexpr Eigen::Index kFrequencyChunk = 64;
// Rows per diagonal block of the back substitution.
constexpr Eigen::Index kRowBlock = 16;
}  // namespace

std::vector<ForcedResponse> SchurSweep::sweep(const WakeExcitation& excitation,
                                              const std::vector<double>& omega_ratios) const {
  const Eigen::Index n = t_.rows();
  // c = U^H (-G F_wake), G = K^{-1}.
  Eigen::VectorXcd gf(n);
  model_.apply_stiffness_inverse(model_.wake_force(excitation), gf);
  const Eigen::VectorXcd c = -(u_.adjoint() * gf);
  const Eigen::Index nf = static_cast<Eigen::Index>(omega_ratios.size());
  Eigen::VectorXcd gammas(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    gammas(f) = gamma_from_omega_ratio(omega_ratios[static_cast<std::size_t>(f)]);
  }
  const double tiny = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * h_norm_;
  const auto singular = [&](Eigen::Index f) {
    std::ostringstream os;
    os.precision(17);
    os << "singular system: H - gamma I is singular to working precision at gamma = "
       << gammas(f).real() << " (omega/omega0 = " << omega_ratios[static_cast<std::size_t>(f)]
       << "): an undamped resonance";
    return SingularSystemError(os.str());
  };
  const detail::WaveTransform waves(blades_, dof_);
  std::vector<ForcedResponse> out(static_cast<std::size_t>(nf));
  const Eigen::Index chunk = std::min(nf, kFrequencyChunk);
  Eigen::MatrixXcd y(n, chunk), x(n, chunk);
  for (Eigen::Index f0 = 0; f0 < nf; f0 += chunk) {
    const Eigen::Index nc = std::min(chunk, nf - f0);
    auto yc = y.leftCols(nc);
    yc = c.replicate(1, nc);
    // Back substitution (T - gamma_f I) y_f = c for the chunk's frequencies, by blocks of rows
    // J = [j0, j1) from the bottom: inside the diagonal block column by column with the shifted
    // pivots T_jj - gamma_f; above it Y(0:j0, :) -= T(0:j0, J) Y(J, :), which does not depend on
    // gamma (the shift lives on the diagonal only): one matrix product for the whole chunk.
    for (Eigen::Index j1 = n; j1 > 0; j1 -= kRowBlock) {
      const Eigen::Index j0 = std::max<Eigen::Index>(0, j1 - kRowBlock);
      for (Eigen::Index f = 0; f < nc; ++f) {
        const cd gamma = gammas(f0 + f);
        for (Eigen::Index j = j1 - 1; j >= j0; --j) {
          const cd pivot = t_(j, j) - gamma;
          if (!(std::norm(pivot) > tiny * tiny)) throw singular(f0 + f);
          const cd yj = (y(j, f) /= pivot);
          y.col(f).segment(j0, j - j0) -= t_.col(j).segment(j0, j - j0) * yj;
        }
      }
      if (j0 > 0) {
        detail::dense_product(t_.block(0, j0, j0, j1 - j0), y.block(j0, 0, j1 - j0, nc),
                              y.block(0, 0, j0, nc), -1.0, 1.0);
      }
    }
    auto xc = x.leftCols(nc);
    detail::dense_product(u_, yc, xc);  // X = U Y
    for (Eigen::Index f = 0; f < nc; ++f) {
      ForcedResponse& r = out[static_cast<std::size_t>(f0 + f)];
      r.omega_ratio = omega_ratios[static_cast<std::size_t>(f0 + f)];
      r.gamma = gammas(f0 + f);
      const Eigen::VectorXcd xf = x.col(f);
      r.blades = detail::unstack(xf, blades_, dof_);
      r.waves = waves.waves(xf);
    }
  }
  return out;
}

ForcedResponse SchurSweep::response(const WakeExcitation& excitation, double omega_ratio) const {
  return sweep(excitation, {omega_ratio}).front();
}

}  // namespace bladerow
