#include "bladerow/solvers/aeroelastic_system.hpp"

#include <utility>

#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/solvers/e_matrix_system.hpp"
#include "bladerow/solvers/physical_system.hpp"

namespace bladerow {

namespace {
AeroelasticSystem make_system(const BladeRow& row, Formulation formulation, Eigen::MatrixXcd op,
                              Eigen::MatrixXcd wake_rhs, Eigen::MatrixXcd to_blades,
                              Eigen::MatrixXcd to_waves) {
  return AeroelasticSystem{formulation,
                           row.size(),
                           row.dof,
                           DenseOperator(std::move(op)),
                           std::move(wake_rhs),
                           std::move(to_blades),
                           std::move(to_waves)};
}
}  // namespace

AeroelasticSystem assemble_system(const BladeRow& row, const AeroTable& table,
                                  Formulation formulation) {
  if (formulation == Formulation::EMatrix) {
    EMatrixSystem sys = assemble_e_matrix(row, table);
    const Eigen::Index n = sys.P.rows();
    return make_system(row, formulation, std::move(sys.P), std::move(sys.wake_rhs),
                       std::move(sys.E),  // X = E Y (eq. 3)
                       Eigen::MatrixXcd::Identity(n, n));
  }
  PhysicalSystem sys = assemble_physical(row, table);
  const Eigen::Index n = sys.H.rows();
  return make_system(row, formulation, std::move(sys.H), std::move(sys.wake_rhs),
                     Eigen::MatrixXcd::Identity(n, n),
                     dft_matrix_inverse(row.size(), dofs_per_blade(row.dof)));  // Y = E^-1 X
}

}  // namespace bladerow
