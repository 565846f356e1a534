#pragma once
// One assembled blade-row problem at one reduced frequency k, in either dense formulation
// (formulation.hpp), in the shape the generic eigen and response solvers consume:
//   op        the LinearOperator (operators/linear_operator.hpp) whose eigenvalues are gamma:
//             P (EMatrix) or H = D + G A_phys (Physical);
//   wake_rhs  column R: the right-hand side of eq. (10) for unit w/V in engine order R;
//   to_blades X = to_blades u  maps a solution u to blade amplitudes (E, or I);
//   to_waves  Y = to_waves u   maps it to travelling-wave amplitudes (I, or E^{-1}).
// At fixed k the A_r, hence op, do not depend on omega (the paper's k-method), so one system
// serves a whole frequency sweep.
#include <Eigen/Core>

#include "bladerow/operators/dense_operator.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/formulation.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

struct AeroelasticSystem {
  Formulation formulation = Formulation::EMatrix;
  int blades = 0;
  DofModel dof = DofModel::Coupled;
  DenseOperator op;
  Eigen::MatrixXcd wake_rhs;
  Eigen::MatrixXcd to_blades;
  Eigen::MatrixXcd to_waves;
};

/// Assembles `row` with `table` in the requested formulation.
AeroelasticSystem assemble_system(const BladeRow& row, const AeroTable& table,
                                  Formulation formulation);

}  // namespace bladerow
