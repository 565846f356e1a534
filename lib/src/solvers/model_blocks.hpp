#pragma once
// Internal building blocks shared by the dense assemblies (E-matrix, physical, tuned).
#include <Eigen/Core>
#include <vector>

#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/solvers/wake_excitation.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow::detail {

/// row.validate(), table.validate(), and table.size() == row.size(); messages start with
/// `where`.
void check_model(const BladeRow& row, const AeroTable& table, const char* where);

/// Unless every blade equals blade 0, std::invalid_argument "<who>: the row is mistuned (blade s
/// differs from blade 0 in <field>); <advice>" (the tuned solvers: solvers/tuned.cpp,
/// fast/tuned_symbol.cpp).
void require_tuned(const BladeRow& row, const char* who, const char* advice);

/// 0 <= R < N and a finite amplitude (std::invalid_argument otherwise).
void check_excitation(const WakeExcitation& excitation, int blades);

/// Indices into the 2-DOF blade-major stacking (h_0, alpha_0, h_1, ...) kept by `dof`.
std::vector<Eigen::Index> kept_indices(int blades, DofModel dof);

/// The rows/columns of a 2x2 block (a 2-vector) kept by `dof`.
Eigen::MatrixXcd restrict_block(const Eigen::Matrix2cd& block, DofModel dof);
Eigen::VectorXcd restrict_vector(const Eigen::Vector2cd& vector, DofModel dof);

/// Block-diagonal [D] and [G] of eq. (11) for the whole row.
void structural_blocks(const BladeRow& row, Eigen::MatrixXcd& D, Eigen::MatrixXcd& G);

/// check_model(row, table, where), then a dense system (EMatrixSystem, PhysicalSystem) with its
/// blades, dofs and the structural blocks D and G set.
template <class System>
System structural_system(const BladeRow& row, const AeroTable& table, const char* where) {
  check_model(row, table, where);
  System sys;
  sys.blades = row.size();
  sys.dofs = dofs_per_blade(row.dof);
  structural_blocks(row, sys.D, sys.G);
  return sys;
}

/// Block-diagonal 2N x 2N matrices of the per-blade axis transforms of aero_table.hpp:
/// S = blockdiag(S(d_s)), T = blockdiag(T(d_s)), d_s = a_s - table.elastic_axis.
void axis_transforms(const BladeRow& row, const AeroTable& table, Eigen::MatrixXcd& S,
                     Eigen::MatrixXcd& T);

/// A stacked vector (length N d) as the N x 2 matrix (h_s/b, alpha_s); a dropped DOF is 0.
Eigen::MatrixXcd unstack(const Eigen::Ref<const Eigen::VectorXcd>& x, int blades, DofModel dof);

}  // namespace bladerow::detail
