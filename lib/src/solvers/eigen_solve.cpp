#include "bladerow/solvers/eigen_solve.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "solvers/mode_builder.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

EigenResult solve_eigen(const AeroelasticSystem& system) {
  const Eigen::MatrixXcd& m = system.op.dense();
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(m, /*computeEigenvectors=*/true);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("solve_eigen: the complex Schur decomposition did not converge");
  }
  const Eigen::MatrixXcd x = system.to_blades * solver.eigenvectors();
  const Eigen::MatrixXcd y = system.to_waves * solver.eigenvectors();
  EigenResult result;
  result.modes.reserve(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index j = 0; j < m.rows(); ++j) {
    result.modes.push_back(detail::make_eigenmode(
        solver.eigenvalues()(j), detail::unstack(x.col(j), system.blades, system.dof),
        detail::unstack(y.col(j), system.blades, system.dof)));
  }
  detail::sort_least_stable_first(result.modes);
  return result;
}

EigenResult eigen_e_matrix(const BladeRow& row, const AeroTable& table) {
  return solve_eigen(assemble_system(row, table, Formulation::EMatrix));
}

EigenResult eigen_physical(const BladeRow& row, const AeroTable& table) {
  return solve_eigen(assemble_system(row, table, Formulation::Physical));
}

}  // namespace bladerow
