#include "bladerow/solvers/eigen_solve.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "linalg/dense_eigen.hpp"
#include "linalg/dense_product.hpp"
#include "solvers/mode_builder.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

namespace {
struct EigenPairs {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;
};

// The E-matrix form stays on Eigen's solver, an implementation independent of LAPACK's, so
// that the tests comparing the two formulations also compare the two eigen-solvers.
EigenPairs eigen_pairs(const Eigen::MatrixXcd& m, Formulation formulation) {
  if (formulation == Formulation::EMatrix) {
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(m, /*computeEigenvectors=*/true);
    if (solver.info() != Eigen::Success) {
      throw std::runtime_error("solve_eigen: the complex Schur decomposition did not converge");
    }
    return {solver.eigenvalues(), solver.eigenvectors()};
  }
  detail::DenseEigenDecomposition d = detail::dense_eigen(m, detail::EigenvectorSides::Right);
  return {std::move(d.values), std::move(d.right)};
}
}  // namespace

EigenResult solve_eigen(const AeroelasticSystem& system) {
  const Eigen::MatrixXcd& m = system.op.dense();
  const EigenPairs pairs = eigen_pairs(m, system.formulation);
  Eigen::MatrixXcd x(system.to_blades.rows(), pairs.vectors.cols());
  Eigen::MatrixXcd y(system.to_waves.rows(), pairs.vectors.cols());
  if (system.formulation == Formulation::EMatrix) {  // all Eigen, as above
    x.noalias() = system.to_blades * pairs.vectors;
    y.noalias() = system.to_waves * pairs.vectors;
  } else {  // two O(n^3) products, as costly as Eigen's eigen-solve itself: BLAS
    detail::dense_product(system.to_blades, pairs.vectors, x);
    detail::dense_product(system.to_waves, pairs.vectors, y);
  }
  EigenResult result;
  result.modes.reserve(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index j = 0; j < m.rows(); ++j) {
    result.modes.push_back(detail::make_eigenmode(
        pairs.values(j), detail::unstack(x.col(j), system.blades, system.dof),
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
