#include "bladerow/fast/row_impedance.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "bladerow/operators/dft_matrix.hpp"
#include "solvers/model_blocks.hpp"
#include "structure/section_stiffness.hpp"

namespace bladerow {

namespace detail {
void check_excitation(const WakeExcitation& excitation, int blades);  // solvers/forced_response.cpp
}

using cd = std::complex<double>;

ImpedanceBlocks impedance_blocks(const BladeProperties& blade, double omega0, DofModel dof) {
  const auto [r2, g_kh, g_ka] = detail::section_stiffness(blade, omega0, "impedance_blocks: ");
  ImpedanceBlocks b;
  switch (dof) {
    case DofModel::Coupled:
      b.mass.resize(2, 2);
      b.mass << blade.mu, blade.mu * blade.x_alpha, blade.mu * blade.x_alpha, blade.mu * r2;
      b.stiffness = Eigen::Vector2cd(g_kh, g_ka);
      break;
    case DofModel::TorsionOnly:
      b.mass = Eigen::MatrixXcd::Constant(1, 1, blade.mu * r2);
      b.stiffness = Eigen::VectorXcd::Constant(1, g_ka);
      break;
    case DofModel::BendingOnly:
      b.mass = Eigen::MatrixXcd::Constant(1, 1, blade.mu);
      b.stiffness = Eigen::VectorXcd::Constant(1, g_kh);
      break;
  }
  return b;
}

namespace {
using AeroParts = RowImpedance::AeroParts;

AeroParts aero_parts(const BladeRow& row, const AeroTable& table) {
  detail::check_model(row, table, "RowImpedance");
  AeroParts p;
  if (has_common_elastic_axis(row)) {
    const AeroTable at_axis = shift_elastic_axis(table, row.blades.front().a);
    for (const auto& c : at_axis.per_r) {
      p.symbol.push_back(detail::restrict_block(c.motion, row.dof));
      p.wake.push_back(detail::restrict_vector(c.wake, row.dof));
    }
  } else {
    for (const auto& c : table.per_r) {
      p.symbol.push_back(c.motion);
      p.wake.push_back(c.wake);
    }
  }
  return p;
}

Eigen::MatrixXcd kept_rows(const Eigen::Matrix2d& m, DofModel dof) {
  const std::vector<Eigen::Index> keep = detail::kept_indices(1, dof);
  return m(keep, Eigen::all).cast<cd>();
}
Eigen::MatrixXcd kept_cols(const Eigen::Matrix2d& m, DofModel dof) {
  const std::vector<Eigen::Index> keep = detail::kept_indices(1, dof);
  return m(Eigen::all, keep).cast<cd>();
}
}  // namespace

RowImpedance::RowImpedance(const BladeRow& row, const AeroTable& table, FftPlanning planning)
    : RowImpedance(row, aero_parts(row, table), table.elastic_axis, planning) {}

RowImpedance::RowImpedance(const BladeRow& row, AeroParts parts, double table_axis,
                           FftPlanning planning)
    : row_(row),
      n_(row.size()),
      d_(dofs_per_blade(row.dof)),
      dof_(row.dof),
      omega0_(reference_frequency(row)),
      common_axis_(has_common_elastic_axis(row)),
      aero_(parts.symbol, planning),
      wake_(std::move(parts.wake)) {
  blocks_.reserve(static_cast<std::size_t>(n_));
  for (const auto& b : row.blades) blocks_.push_back(impedance_blocks(b, omega0_, dof_));
  if (!common_axis_) {
    for (const auto& b : row.blades) {
      const double d = b.a - table_axis;
      load_.push_back(kept_rows(load_axis_transform(d), dof_));
      motion_.push_back(kept_cols(motion_axis_transform(d), dof_));
    }
  }
  columns_ = aero_.columns();
}

Eigen::MatrixXcd RowImpedance::load_map(int s) const {
  return common_axis_ ? Eigen::MatrixXcd::Identity(d_, d_) : load_[static_cast<std::size_t>(s)];
}
Eigen::MatrixXcd RowImpedance::motion_map(int s) const {
  return common_axis_ ? Eigen::MatrixXcd::Identity(d_, d_) : motion_[static_cast<std::size_t>(s)];
}

Eigen::MatrixXcd RowImpedance::influence(int s, int t) const {
  const Eigen::MatrixXcd& c = columns_[static_cast<std::size_t>(((s - t) % n_ + n_) % n_)];
  if (common_axis_) return c;
  return load_[static_cast<std::size_t>(s)] * c * motion_[static_cast<std::size_t>(t)];
}

void RowImpedance::apply_aero(const Eigen::Ref<const Eigen::VectorXcd>& x,
                              Eigen::Ref<Eigen::VectorXcd> y) const {
  y.setZero();
  add_aero(x, y);
}

void RowImpedance::add_aero(const Eigen::Ref<const Eigen::VectorXcd>& x,
                            Eigen::Ref<Eigen::VectorXcd> y) const {
  if (x.size() != size() || y.size() != size()) {
    throw std::invalid_argument("RowImpedance: vector length must be N d = " +
                                std::to_string(size()));
  }
  if (common_axis_) {
    aero_.perform_op_add(x, y);
    return;
  }
  Eigen::VectorXcd u(2 * n_), v(2 * n_);
  for (int s = 0; s < n_; ++s) u.segment<2>(2 * s) = motion_[s] * x.segment(s * d_, d_);
  aero_.perform_op(u, v);
  for (int s = 0; s < n_; ++s) y.segment(s * d_, d_) += load_[s] * v.segment<2>(2 * s);
}

void RowImpedance::apply(std::complex<double> gamma, const Eigen::Ref<const Eigen::VectorXcd>& x,
                         Eigen::Ref<Eigen::VectorXcd> y) const {
  if (x.size() != size() || y.size() != size()) {
    throw std::invalid_argument("RowImpedance: vector length must be N d = " +
                                std::to_string(size()));
  }
  // y = blockdiag(M_s - gamma K_s) x, then y += A_phys x by FFT.
  if (d_ == 2) {
    for (int s = 0; s < n_; ++s) {
      const ImpedanceBlocks& b = blocks_[static_cast<std::size_t>(s)];
      const cd x0 = x(2 * s), x1 = x(2 * s + 1);
      y(2 * s) = (b.mass(0, 0) - gamma * b.stiffness(0)) * x0 + b.mass(0, 1) * x1;
      y(2 * s + 1) = b.mass(1, 0) * x0 + (b.mass(1, 1) - gamma * b.stiffness(1)) * x1;
    }
  } else {
    for (int s = 0; s < n_; ++s) {
      const ImpedanceBlocks& b = blocks_[static_cast<std::size_t>(s)];
      y(s) = (b.mass(0, 0) - gamma * b.stiffness(0)) * x(s);
    }
  }
  add_aero(x, y);
}

void RowImpedance::apply_stiffness(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                   Eigen::Ref<Eigen::VectorXcd> y) const {
  for (int s = 0; s < n_; ++s) {
    y.segment(s * d_, d_) = blocks_[s].stiffness.cwiseProduct(x.segment(s * d_, d_));
  }
}

void RowImpedance::apply_stiffness_inverse(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                           Eigen::Ref<Eigen::VectorXcd> y) const {
  for (int s = 0; s < n_; ++s) {
    y.segment(s * d_, d_) = x.segment(s * d_, d_).cwiseQuotient(blocks_[s].stiffness);
  }
}

void RowImpedance::apply_mass(const Eigen::Ref<const Eigen::VectorXcd>& x,
                              Eigen::Ref<Eigen::VectorXcd> y) const {
  for (int s = 0; s < n_; ++s) y.segment(s * d_, d_) = blocks_[s].mass * x.segment(s * d_, d_);
}

Eigen::VectorXcd RowImpedance::wake_force(const WakeExcitation& excitation) const {
  detail::check_excitation(excitation, n_);
  const int r = excitation.engine_order;
  Eigen::VectorXcd f(size());
  const Eigen::VectorXcd& ad = wake_[static_cast<std::size_t>(r)];
  for (int s = 0; s < n_; ++s) {
    const cd phase = dft_phase(s, r, n_) * excitation.amplitude;  // e^{i beta_R s} q_R
    if (common_axis_) {
      f.segment(s * d_, d_) = ad * phase;
    } else {
      f.segment(s * d_, d_) = load_[s] * ad * phase;
    }
  }
  return f;
}

std::complex<double> RowImpedance::eigenvalue_sum() const {
  // trace(K^{-1}(M + A)) = sum_s sum_j (M_s + A_ss)_jj / K_s,jj, A_ss = L_s c_0 R_s.
  cd sum = 0.0;
  for (int s = 0; s < n_; ++s) {
    const Eigen::MatrixXcd a_ss = influence(s, s);
    for (int j = 0; j < d_; ++j) {
      sum += (blocks_[s].mass(j, j) + a_ss(j, j)) / blocks_[s].stiffness(j);
    }
  }
  return sum;
}

Eigen::MatrixXcd RowImpedance::to_dense(std::complex<double> gamma) const {
  Eigen::MatrixXcd z(size(), size());
  for (int s = 0; s < n_; ++s) {
    for (int t = 0; t < n_; ++t) z.block(s * d_, t * d_, d_, d_) = influence(s, t);
    z.block(s * d_, s * d_, d_, d_) += blocks_[s].mass;
    z.block(s * d_, s * d_, d_, d_).diagonal() -= gamma * blocks_[s].stiffness;
  }
  return z;
}

}  // namespace bladerow
