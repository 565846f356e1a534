// The periodic-row groups of spectral_model.hpp (tuned rows: P = 1).
#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/structure/dof_model.hpp"
#include "bladerow/structure/section_matrices.hpp"
#include "flutter/spectral_model_impl.hpp"
#include "solvers/mode_builder.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow::detail {

namespace {

using cd = std::complex<double>;

class PeriodicModel final : public SpectralModel {
 public:
  PeriodicModel(const BladeRow& row, int period)
      : n_(row.size()),
        p_(period),
        groups_(row.size() / period),
        dof_(row.dof),
        d_(dofs_per_blade(row.dof)) {
    const double omega0 = reference_frequency(row);
    for (int p = 0; p < p_; ++p) {
      const BladeProperties& b = row.blades[static_cast<std::size_t>(p)];
      section_.push_back(section_matrices(b, omega0, dof_));
      axis_.push_back(b.a);
    }
  }

  std::string path() const override { return p_ == 1 ? "tuned" : "periodic"; }
  int groups() const override { return groups_; }
  int group_size(int) const override { return p_ * d_; }

  /// Wave r_j = rho + j N' of group rho.
  int wave(int rho, int j) const { return rho + j * groups_; }

  /// H_rho of spectral_model.hpp, (P d) x (P d).
  Eigen::MatrixXcd block(int rho, const AeroTable& table) const {
    // C_rho(delta) for delta = p - q in [-(P-1), P-1], about the table's axis.
    std::vector<Eigen::Matrix2cd> c(static_cast<std::size_t>(2 * p_ - 1), Eigen::Matrix2cd::Zero());
    for (int j = 0; j < p_; ++j) {
      const int r = wave(rho, j);
      const Eigen::Matrix2cd& a = table.per_r[static_cast<std::size_t>(r)].motion;
      for (int delta = -(p_ - 1); delta <= p_ - 1; ++delta) {
        c[static_cast<std::size_t>(delta + p_ - 1)] += dft_phase(delta, r, n_) * a;
      }
    }
    const int m = p_ * d_;
    Eigen::MatrixXcd h(m, m);
    for (int p = 0; p < p_; ++p) {
      const Eigen::Matrix2d s = load_axis_transform(axis_[p] - table.elastic_axis);
      for (int q = 0; q < p_; ++q) {
        const Eigen::Matrix2d t = motion_axis_transform(axis_[q] - table.elastic_axis);
        const Eigen::Matrix2cd b = s.cast<cd>() * c[static_cast<std::size_t>(p - q + p_ - 1)] *
                                   t.cast<cd>() / static_cast<double>(p_);
        Eigen::MatrixXcd hb = section_[p].G * restrict_block(b, dof_);
        if (p == q) hb += section_[p].D;
        h.block(p * d_, q * d_, d_, d_) = hb;
      }
    }
    return h;
  }

  /// Y_{r_j} = (1/P) sum_p u_p e^{-i beta_{r_j} p}, j = 0 .. P-1 (P x d).
  Eigen::MatrixXcd group_waves(int rho, const Eigen::VectorXcd& u) const {
    Eigen::MatrixXcd y = Eigen::MatrixXcd::Zero(p_, d_);
    for (int j = 0; j < p_; ++j) {
      const int r = wave(rho, j);
      for (int p = 0; p < p_; ++p) {
        y.row(j) += std::conj(dft_phase(p, r, n_)) * u.segment(p * d_, d_).transpose();
      }
    }
    return y / static_cast<double>(p_);
  }

  void check_table(const AeroTable& table) const {
    if (table.size() != n_) {
      throw std::invalid_argument(path() + " eigen-solve: the aerodynamic table has " +
                                  std::to_string(table.size()) + " entries, the row " +
                                  std::to_string(n_) + " blades");
    }
  }

  std::vector<ModeSet> solve_all(double k, const AeroTable& table) const override {
    table.validate();
    return SpectralModel::solve_all(k, table);
  }

  ModeSet solve(int rho, double k, const AeroTable& table) const override {
    check_group(rho, groups_, "periodic");
    check_table(table);
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(block(rho, table), true);
    if (solver.info() != Eigen::Success) {
      throw std::runtime_error(path() + " eigen-solve failed for group " + std::to_string(rho) +
                               " at k = " + std::to_string(k));
    }
    ModeSet set;
    set.k = k;
    set.group = rho;
    const int m = p_ * d_;
    set.vectors.resize(m, m);
    for (int j = 0; j < m; ++j) {
      const cd g = solver.eigenvalues()(j);
      Eigen::VectorXcd u = solver.eigenvectors().col(j);
      u /= u.norm();
      const Eigen::MatrixXcd y = group_waves(rho, u);
      Eigen::Index best = 0;
      y.rowwise().norm().maxCoeff(&best);
      set.gamma.push_back(g);
      set.frequency.push_back(frequency_from_gamma(g));
      set.dominant_r.push_back(wave(rho, static_cast<int>(best)));
      set.vectors.col(j) = u;
    }
    return set;
  }

  Eigen::MatrixXcd group_matrix(int rho, const AeroTable& table) const override {
    check_group(rho, groups_, "periodic");
    check_table(table);
    return block(rho, table);
  }

  int dominant_wave(int rho, const Eigen::VectorXcd& u) const override {
    Eigen::Index best = 0;
    group_waves(rho, u).rowwise().norm().maxCoeff(&best);
    return wave(rho, static_cast<int>(best));
  }

  Eigenmode mode(int rho, const AeroTable&, cd gamma, const Eigen::VectorXcd& u) const override {
    check_group(rho, groups_, "periodic");
    Eigen::MatrixXcd blades = Eigen::MatrixXcd::Zero(n_, 2);
    for (int nn = 0; nn < groups_; ++nn) {
      const cd phase = dft_phase(static_cast<long long>(nn) * p_, rho, n_);  // e^{2 pi i rho n/N'}
      for (int p = 0; p < p_; ++p) {
        for (int j = 0; j < d_; ++j) {
          blades(nn * p_ + p, full_dof_index(dof_, j)) = phase * u(p * d_ + j);
        }
      }
    }
    Eigen::MatrixXcd waves = Eigen::MatrixXcd::Zero(n_, 2);
    const Eigen::MatrixXcd y = group_waves(rho, u);
    for (int j = 0; j < p_; ++j) {
      for (int l = 0; l < d_; ++l) waves(wave(rho, j), full_dof_index(dof_, l)) = y(j, l);
    }
    return make_eigenmode(gamma, std::move(blades), std::move(waves));
  }

 private:
  int n_, p_, groups_;
  DofModel dof_;
  int d_;
  std::vector<SectionMatrices> section_;
  std::vector<double> axis_;
};

}  // namespace

void check_group(int group, int groups, const char* where) {
  if (group < 0 || group >= groups) {
    throw std::out_of_range(std::string(where) + ": group " + std::to_string(group) +
                            " outside [0, " + std::to_string(groups) + ")");
  }
}

std::unique_ptr<SpectralModel> make_periodic_model(const BladeRow& row, int period) {
  return std::make_unique<PeriodicModel>(row, period);
}

}  // namespace bladerow::detail
