#include "bladerow/fast/tuned_symbol.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "bladerow/operators/dense_operator.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "fast/block_kernels.hpp"
#include "fast/wave_output.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

namespace detail {
void check_excitation(const WakeExcitation& excitation, int blades);  // solvers/forced_response.cpp
}

using detail::cd;

TunedSymbol::TunedSymbol(const BladeRow& row, const AeroTable& table)
    : TunedSymbol(RowImpedance(row, table), row.blades.front()) {
  detail::require_tuned(row, "TunedSymbol", "use the Woodbury, Krylov or dense solver");
}

TunedSymbol::TunedSymbol(const RowImpedance& model, const BladeProperties& reference)
    : n_(model.blades()), d_(model.dofs()), dof_(model.dof()) {
  if (!model.common_axis() || reference.a != model.row().blades.front().a) {
    throw std::invalid_argument(
        "TunedSymbol: the tuned part needs every blade and the reference on one elastic axis "
        "(mistuned axes make the aerodynamic matrix non-circulant; use the Krylov or dense "
        "solver)");
  }
  ref_ = impedance_blocks(reference, model.omega0(), dof_);
  base_ = model.aero().flat_symbol();  // A_r
  for (int r = 0; r < n_; ++r) {
    for (int i = 0; i < d_; ++i) {
      for (int j = 0; j < d_; ++j) {
        base_[static_cast<std::size_t>(r) * d_ * d_ + i * d_ + j] += ref_.mass(i, j);
      }
    }
    wake_.push_back(model.wake_symbol(r));
  }
}

Eigen::MatrixXcd TunedSymbol::impedance(int r, std::complex<double> gamma) const {
  Eigen::MatrixXcd t = detail::block_at(base_.data(), r, d_);
  t.diagonal() -= gamma * ref_.stiffness;
  return t;
}

std::vector<cd> TunedSymbol::impedance_flat(std::complex<double> gamma) const {
  std::vector<cd> t = base_;
  for (int r = 0; r < n_; ++r) {
    for (int i = 0; i < d_; ++i) {
      t[static_cast<std::size_t>(r) * d_ * d_ + i * d_ + i] -= gamma * ref_.stiffness(i);
    }
  }
  return t;
}

std::vector<Eigen::MatrixXcd> TunedSymbol::wave_matrices() const {
  std::vector<Eigen::MatrixXcd> p;
  p.reserve(static_cast<std::size_t>(n_));
  for (int r = 0; r < n_; ++r) {
    p.push_back(ref_.stiffness.cwiseInverse().asDiagonal() * detail::block_at(base_.data(), r, d_));
  }
  return p;
}

std::vector<TunedMode> TunedSymbol::eigen() const {
  std::vector<TunedMode> modes;
  modes.reserve(static_cast<std::size_t>(n_) * d_);
  for (int r = 0; r < n_; ++r) {
    const Eigen::MatrixXcd p =
        ref_.stiffness.cwiseInverse().asDiagonal() * detail::block_at(base_.data(), r, d_);
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(p, true);
    if (solver.info() != Eigen::Success) {
      throw std::runtime_error("TunedSymbol::eigen: eigen-solver failed for r = " +
                               std::to_string(r));
    }
    for (int j = 0; j < d_; ++j) {
      TunedMode m;
      m.r = r;
      m.gamma = solver.eigenvalues()(j);
      m.frequency = frequency_from_gamma(m.gamma);
      m.wave = detail::normalise_like_mode(solver.eigenvectors().col(j));
      modes.push_back(std::move(m));
    }
  }
  std::stable_sort(modes.begin(), modes.end(), [](const TunedMode& x, const TunedMode& y) {
    if (x.frequency.mu_bar != y.frequency.mu_bar) return x.frequency.mu_bar > y.frequency.mu_bar;
    return x.frequency.nu_bar > y.frequency.nu_bar;
  });
  return modes;
}

Eigenmode TunedSymbol::expand(const TunedMode& mode) const {
  Eigenmode out;
  out.gamma = mode.gamma;
  out.frequency = mode.frequency;
  out.blades = detail::wave_blades(mode.wave, mode.r, n_, dof_);
  out.waves = detail::single_wave(mode.wave, mode.r, n_, dof_);
  out.wave_content = out.waves.rowwise().norm();
  out.dominant_r = mode.r;
  return out;
}

ForcedResponse TunedSymbol::response(const WakeExcitation& excitation, double omega_ratio) const {
  detail::check_excitation(excitation, n_);
  const int r = excitation.engine_order;
  ForcedResponse out;
  out.omega_ratio = omega_ratio;
  out.gamma = gamma_from_omega_ratio(omega_ratio);
  // T_R(gamma) y = -AD_R q_R, the impedance form of [P_R - I gamma] Y_R = -G_0 AD_R q_R.
  const Eigen::MatrixXcd t = impedance(r, out.gamma);
  // DenseShiftSolver(T, 0) factorises T with the library's singularity criterion.
  const Eigen::VectorXcd y =
      DenseShiftSolver(t, 0.0).solve(-wake_[static_cast<std::size_t>(r)] * excitation.amplitude);
  out.blades = detail::wave_blades(y, r, n_, dof_);
  out.waves = detail::single_wave(y, r, n_, dof_);
  return out;
}

}  // namespace bladerow
