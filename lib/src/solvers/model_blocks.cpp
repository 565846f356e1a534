#include "solvers/model_blocks.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "bladerow/structure/blade_field.hpp"
#include "bladerow/structure/section_matrices.hpp"

namespace bladerow::detail {

void check_model(const BladeRow& row, const AeroTable& table, const char* where) {
  row.validate();
  table.validate();
  if (table.size() != row.size()) {
    throw std::invalid_argument(std::string(where) + ": the aerodynamic table has " +
                                std::to_string(table.size()) +
                                " entries but the row has N = " + std::to_string(row.size()) +
                                " blades (one entry per r = 0 .. N-1 is required)");
  }
}

void require_tuned(const BladeRow& row, const char* who, const char* advice) {
  for (int s = 1; s < row.size(); ++s) {
    if (row.blades[s] == row.blades[0]) continue;
    for (BladeField f :
         {BladeField::Mu, BladeField::RAlpha, BladeField::XAlpha, BladeField::ElasticAxis,
          BladeField::OmegaH, BladeField::OmegaAlpha, BladeField::ZetaH, BladeField::ZetaAlpha}) {
      if (get_field(row.blades[s], f) != get_field(row.blades[0], f)) {
        throw std::invalid_argument(std::string(who) + ": the row is mistuned (blade " +
                                    std::to_string(s) + " differs from blade 0 in " + ToString(f) +
                                    "); " + advice);
      }
    }
  }
}

void check_excitation(const WakeExcitation& excitation, int blades) {
  if (excitation.engine_order < 0 || excitation.engine_order >= blades) {
    throw std::invalid_argument(
        "engine order R must satisfy 0 <= R < N = " + std::to_string(blades) + " (got " +
        std::to_string(excitation.engine_order) +
        "; the wake coefficients depend on beta_R = 2 pi R / N only, so reduce R modulo N)");
  }
  if (!std::isfinite(excitation.amplitude.real()) || !std::isfinite(excitation.amplitude.imag())) {
    throw std::invalid_argument("wake amplitude w/V must be finite");
  }
}

std::vector<Eigen::Index> kept_indices(int blades, DofModel dof) {
  std::vector<Eigen::Index> idx;
  const int d = dofs_per_blade(dof);
  idx.reserve(static_cast<std::size_t>(blades * d));
  for (int s = 0; s < blades; ++s) {
    for (int j = 0; j < d; ++j) idx.push_back(2 * s + full_dof_index(dof, j));
  }
  return idx;
}

Eigen::MatrixXcd restrict_block(const Eigen::Matrix2cd& block, DofModel dof) {
  if (dof == DofModel::Coupled) return block;
  const int k = full_dof_index(dof, 0);
  return Eigen::MatrixXcd::Constant(1, 1, block(k, k));
}

Eigen::VectorXcd restrict_vector(const Eigen::Vector2cd& vector, DofModel dof) {
  if (dof == DofModel::Coupled) return vector;
  return Eigen::VectorXcd::Constant(1, vector(full_dof_index(dof, 0)));
}

void structural_blocks(const BladeRow& row, Eigen::MatrixXcd& D, Eigen::MatrixXcd& G) {
  const int n = row.size();
  const int d = dofs_per_blade(row.dof);
  const double omega0 = reference_frequency(row);
  D = Eigen::MatrixXcd::Zero(n * d, n * d);
  G = Eigen::MatrixXcd::Zero(n * d, n * d);
  for (int s = 0; s < n; ++s) {
    const SectionMatrices m = section_matrices(row.blades[s], omega0, row.dof);
    D.block(s * d, s * d, d, d) = m.D;
    G.block(s * d, s * d, d, d) = m.G;
  }
}

void axis_transforms(const BladeRow& row, const AeroTable& table, Eigen::MatrixXcd& S,
                     Eigen::MatrixXcd& T) {
  const int n = row.size();
  S = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  T = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  for (int s = 0; s < n; ++s) {
    const double d = row.blades[s].a - table.elastic_axis;
    S.block<2, 2>(2 * s, 2 * s) = load_axis_transform(d).cast<std::complex<double>>();
    T.block<2, 2>(2 * s, 2 * s) = motion_axis_transform(d).cast<std::complex<double>>();
  }
}

Eigen::MatrixXcd unstack(const Eigen::Ref<const Eigen::VectorXcd>& x, int blades, DofModel dof) {
  const int d = dofs_per_blade(dof);
  if (x.size() != static_cast<Eigen::Index>(blades) * d) {
    throw std::invalid_argument("unstack: vector length does not match N d");
  }
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(blades, 2);
  for (int s = 0; s < blades; ++s) {
    for (int j = 0; j < d; ++j) out(s, full_dof_index(dof, j)) = x(s * d + j);
  }
  return out;
}

}  // namespace bladerow::detail
