#include "bladerow/solvers/tuned.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

#include "bladerow/operators/dense_operator.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/structure/section_matrices.hpp"
#include "solvers/mode_builder.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

namespace detail {
namespace {
/// N x 2 blade amplitudes of the pure wave r with amplitude y (d-vector).
Eigen::MatrixXcd wave_blades(const Eigen::VectorXcd& y, int r, int n, DofModel dof) {
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(n, 2);
  const int d = dofs_per_blade(dof);
  for (int s = 0; s < n; ++s) {
    for (int j = 0; j < d; ++j) out(s, full_dof_index(dof, j)) = y(j) * dft_phase(s, r, n);
  }
  return out;
}

Eigen::MatrixXcd wave_only(const Eigen::VectorXcd& y, int r, int n, DofModel dof) {
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(n, 2);
  for (int j = 0; j < dofs_per_blade(dof); ++j) out(r, full_dof_index(dof, j)) = y(j);
  return out;
}
}  // namespace
}  // namespace detail

std::vector<Eigen::MatrixXcd> tuned_wave_matrices(const BladeRow& row, const AeroTable& table) {
  detail::check_model(row, table, "tuned_wave_matrices");
  detail::require_tuned(row, "tuned solver", "use the E-matrix or physical formulation");
  const BladeProperties& blade = row.blades.front();
  const SectionMatrices m = section_matrices(blade, reference_frequency(row), row.dof);
  const AeroTable at_axis = shift_elastic_axis(table, blade.a);
  std::vector<Eigen::MatrixXcd> p;
  p.reserve(at_axis.per_r.size());
  for (const auto& c : at_axis.per_r) {
    p.push_back(m.D + m.G * detail::restrict_block(c.motion, row.dof));  // P_r = D_0 + G_0 A_r
  }
  return p;
}

EigenResult eigen_tuned(const BladeRow& row, const AeroTable& table) {
  const std::vector<Eigen::MatrixXcd> p = tuned_wave_matrices(row, table);
  const int n = row.size();
  EigenResult result;
  for (int r = 0; r < n; ++r) {
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(p[r], true);
    if (solver.info() != Eigen::Success) {
      throw std::runtime_error("eigen_tuned: eigen-solver failed for r = " + std::to_string(r));
    }
    for (Eigen::Index j = 0; j < p[r].rows(); ++j) {
      const Eigen::VectorXcd y = solver.eigenvectors().col(j);
      result.modes.push_back(detail::make_eigenmode(solver.eigenvalues()(j),
                                                    detail::wave_blades(y, r, n, row.dof),
                                                    detail::wave_only(y, r, n, row.dof)));
    }
  }
  detail::sort_least_stable_first(result.modes);
  return result;
}

ForcedResponse response_tuned(const BladeRow& row, const AeroTable& table,
                              const WakeExcitation& excitation, double omega_ratio) {
  const std::vector<Eigen::MatrixXcd> p = tuned_wave_matrices(row, table);
  const int n = row.size();
  detail::check_excitation(excitation, n);
  const int r = excitation.engine_order;
  const BladeProperties& blade = row.blades.front();
  const SectionMatrices m = section_matrices(blade, reference_frequency(row), row.dof);
  const Eigen::VectorXcd ad = detail::restrict_vector(
      shift_elastic_axis(table.per_r[r], table.elastic_axis, blade.a).wake, row.dof);
  ForcedResponse out;
  out.omega_ratio = omega_ratio;
  out.gamma = gamma_from_omega_ratio(omega_ratio);
  // [P_R - I gamma] Y_R = -G_0 AD_R q_R.
  const Eigen::VectorXcd y =
      DenseShiftSolver(p[r], out.gamma).solve(-(m.G * ad) * excitation.amplitude);
  out.blades = detail::wave_blades(y, r, n, row.dof);
  out.waves = detail::wave_only(y, r, n, row.dof);
  return out;
}

}  // namespace bladerow
