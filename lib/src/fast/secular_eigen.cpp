#include "bladerow/fast/secular_eigen.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "bladerow/fast/woodbury_solver.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "fast/block_kernels.hpp"
#include "fast/fft_engine.hpp"
#include "fast/tuned_green.hpp"
#include "fast/wave_output.hpp"
#include "solvers/mode_builder.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

using detail::cd;

void SecularEigenOptions::validate() const {
  if (max_iterations < 1) {
    throw std::invalid_argument("SecularEigenOptions: max_iterations must be >= 1 (got " +
                                std::to_string(max_iterations) + ")");
  }
  if (!(step_tolerance > 0.0) || !(trace_tolerance > 0.0)) {
    throw std::invalid_argument(
        "SecularEigenOptions: step_tolerance and trace_tolerance must be > 0");
  }
  if (reference) reference->validate();
}

std::string SecularEigenSummary::BriefReport() const {
  std::ostringstream os;
  os << "secular eigen (Aberth): " << roots << " roots, m = " << mistuned_blades << ", "
     << persisting << " persisting tuned, " << iterations << " sweeps, "
     << (converged ? "converged" : "NOT converged") << ", trace error " << trace_error
     << (complete ? " (complete)" : " (INCOMPLETE)");
  if (max_residual > 0.0) os << ", max mode residual " << max_residual;
  return os.str();
}

namespace {

using RowMap = Eigen::Map<const Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

struct TunedEigen {
  int r = 0;
  cd lambda;
  Eigen::VectorXcd v;  // right vector of (B_r - lambda K_0)
  cd first_order = 0.0;
};

// The secular function's pieces at one gamma.
class Secular {
 public:
  Secular(const WoodburySolver& ws, std::vector<cd> poles, std::vector<std::pair<cd, int>> defl)
      : ws_(ws),
        n_(ws.model().blades()),
        d_(ws.model().dofs()),
        m_(ws.mistuned_count()),
        poles_(std::move(poles)),
        deflated_(std::move(defl)) {
    // Distinct differences s_i - s_j (mod N) and their index.
    diff_index_.assign(static_cast<std::size_t>(m_) * m_, 0);
    std::vector<int> where(static_cast<std::size_t>(n_), -1);
    const std::vector<int>& set = ws.mistuned();
    for (int i = 0; i < m_; ++i) {
      for (int j = 0; j < m_; ++j) {
        const int diff = ((set[i] - set[j]) % n_ + n_) % n_;
        if (where[diff] < 0) {
          where[diff] = static_cast<int>(diffs_.size());
          diffs_.push_back(diff);
        }
        diff_index_[i * m_ + j] = where[diff];
      }
    }
    use_fft_ = static_cast<double>(diffs_.size()) > 2.0 * std::log2(static_cast<double>(n_)) + 2;
    if (use_fft_) fft_ = std::make_unique<detail::FftEngine>(n_, d_ * d_);
    twiddle_.resize(static_cast<std::size_t>(n_));
    for (int k = 0; k < n_; ++k) twiddle_[k] = dft_phase(k, 1, n_);
  }

  // p'/p at gamma (deflated); false if T(gamma) is exactly singular there.
  bool log_derivative(cd gamma, cd* out) {
    if (!evaluate(gamma)) return false;
    cd sum = 0.0;
    for (cd l : poles_) sum += 1.0 / (gamma - l);
    for (const auto& [l, count] : deflated_) sum -= static_cast<double>(count) / (gamma - l);
    if (m_ == 0) {
      *out = sum;
      return true;
    }
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(s_);
    const cd tr = lu.solve(ds_).trace();
    *out = sum + tr;
    return std::isfinite(out->real()) && std::isfinite(out->imag());
  }

  // S(gamma) (after evaluate).
  const Eigen::MatrixXcd& s() const { return s_; }

  bool evaluate(cd gamma) {
    const std::vector<cd> t = ws_.tuned().impedance_flat(gamma);
    tinv_.resize(t.size());
    if (detail::invert_blocks(n_, d_, t.data(), 0.0, tinv_.data()) == 0.0) return false;
    if (m_ == 0) return true;
    // Symbol of T^{-1} K_0 T^{-1} (derivative of T^{-1}).
    const Eigen::VectorXcd& k0 = ws_.tuned().reference().stiffness;
    dtinv_.resize(t.size());
    const int dd = d_ * d_;
    for (int r = 0; r < n_; ++r) {
      const RowMap a(tinv_.data() + static_cast<std::size_t>(r) * dd, d_, d_);
      Eigen::Map<Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> b(
          dtinv_.data() + static_cast<std::size_t>(r) * dd, d_, d_);
      b = a * k0.asDiagonal() * a;
    }
    green_at_differences(tinv_, g_);
    green_at_differences(dtinv_, dg_);
    const int md = m_ * d_;
    Eigen::MatrixXcd g(md, md), dg(md, md);
    for (int i = 0; i < m_; ++i) {
      for (int j = 0; j < m_; ++j) {
        const int k = diff_index_[i * m_ + j];
        g.block(i * d_, j * d_, d_, d_) =
            RowMap(g_.data() + static_cast<std::size_t>(k) * dd, d_, d_);
        dg.block(i * d_, j * d_, d_, d_) =
            RowMap(dg_.data() + static_cast<std::size_t>(k) * dd, d_, d_);
      }
    }
    s_ = Eigen::MatrixXcd::Identity(md, md);
    ds_.resize(md, md);
    for (int i = 0; i < m_; ++i) {
      Eigen::MatrixXcd c = ws_.mass_deviation(i);
      c.diagonal() -= gamma * ws_.stiffness_deviation(i);
      s_.middleRows(i * d_, d_) += c * g.middleRows(i * d_, d_);
      ds_.middleRows(i * d_, d_) =
          c * dg.middleRows(i * d_, d_) -
          ws_.stiffness_deviation(i).asDiagonal() * g.middleRows(i * d_, d_);
    }
    return true;
  }

 private:
  // out[k] = (1/N) sum_r sym_r e^{i beta_r diffs_[k]} for every distinct difference.
  void green_at_differences(const std::vector<cd>& sym, std::vector<cd>& out) {
    const int dd = d_ * d_;
    out.assign(diffs_.size() * dd, 0.0);
    if (use_fft_) {
      full_.resize(sym.size());
      fft_->backward(sym.data(), full_.data());
      for (std::size_t k = 0; k < diffs_.size(); ++k) {
        for (int e = 0; e < dd; ++e) {
          out[k * dd + e] = full_[static_cast<std::size_t>(diffs_[k]) * dd + e] / double(n_);
        }
      }
      return;
    }
    for (std::size_t k = 0; k < diffs_.size(); ++k) {
      const int step = diffs_[k];
      int idx = 0;
      cd* o = out.data() + k * dd;
      for (int r = 0; r < n_; ++r) {
        const cd w = twiddle_[idx];
        const cd* sr = sym.data() + static_cast<std::size_t>(r) * dd;
        for (int e = 0; e < dd; ++e) o[e] += sr[e] * w;
        idx += step;
        if (idx >= n_) idx -= n_;
      }
      for (int e = 0; e < dd; ++e) o[e] /= double(n_);
    }
  }

  const WoodburySolver& ws_;
  int n_, d_, m_;
  std::vector<cd> poles_;
  std::vector<std::pair<cd, int>> deflated_;
  std::vector<int> diffs_;
  std::vector<int> diff_index_;
  bool use_fft_ = false;
  std::unique_ptr<detail::FftEngine> fft_;
  std::vector<cd> twiddle_, tinv_, dtinv_, g_, dg_, full_;
  Eigen::MatrixXcd s_, ds_;
};

std::vector<TunedEigen> tuned_eigen(const WoodburySolver& ws) {
  const TunedSymbol& tuned = ws.tuned();
  const int n = tuned.blades(), d = tuned.dofs();
  const Eigen::VectorXcd& k0 = tuned.reference().stiffness;
  std::vector<TunedEigen> out;
  out.reserve(static_cast<std::size_t>(n) * d);
  for (int r = 0; r < n; ++r) {
    const Eigen::MatrixXcd p = k0.cwiseInverse().asDiagonal() * tuned.impedance(r, 0.0);
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(p, true);
    if (es.info() != Eigen::Success) {
      throw std::runtime_error("eigen_secular: tuned eigen-solve failed for r = " +
                               std::to_string(r));
    }
    const Eigen::MatrixXcd& v = es.eigenvectors();
    const Eigen::FullPivLU<Eigen::MatrixXcd> vlu(v);
    const bool diagonalisable = vlu.isInvertible() && vlu.rcond() > 1e-8;
    const Eigen::MatrixXcd u =
        diagonalisable ? Eigen::MatrixXcd(vlu.inverse()) : Eigen::MatrixXcd::Zero(d, d);
    for (int j = 0; j < d; ++j) {
      TunedEigen t;
      t.r = r;
      t.lambda = es.eigenvalues()(j);
      t.v = v.col(j);
      if (diagonalisable) {
        // delta gamma = sum_s u^T K0^{-1} dZ_s(lambda) v / N   (u^T v = 1).
        cd sum = 0.0;
        for (int i = 0; i < ws.mistuned_count(); ++i) {
          Eigen::MatrixXcd c = ws.mass_deviation(i);
          c.diagonal() -= t.lambda * ws.stiffness_deviation(i);
          sum += (u.row(j) * k0.cwiseInverse().asDiagonal() * c * t.v)(0);
        }
        t.first_order = sum / static_cast<double>(n);
      }
      out.push_back(std::move(t));
    }
  }
  return out;
}

// Union of tuned eigenvalues closer than tol (exact degeneracies).
std::vector<std::vector<int>> clusters(const std::vector<TunedEigen>& t, double tol) {
  std::vector<int> order(t.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return t[a].lambda.real() < t[b].lambda.real(); });
  std::vector<int> parent(t.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t a = 0; a < order.size(); ++a) {
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      if (t[order[b]].lambda.real() - t[order[a]].lambda.real() > tol) break;
      if (std::abs(t[order[b]].lambda - t[order[a]].lambda) <= tol) {
        parent[find(order[b])] = find(order[a]);
      }
    }
  }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(t.size(), -1);
  for (int i : order) {
    const int root = find(i);
    if (group_of[root] < 0) {
      group_of[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of[root]].push_back(i);
  }
  return groups;
}

}  // namespace

EigenResult eigen_secular(const BladeRow& row, const AeroTable& table,
                          const SecularEigenOptions& options, SecularEigenSummary* summary) {
  options.validate();
  WoodburyOptions wo;
  wo.reference = options.reference;
  const WoodburySolver ws(row, table, wo);
  const RowImpedance& model = ws.model();
  const int n = model.blades(), d = model.dofs(), m = ws.mistuned_count();
  const std::vector<int>& set = ws.mistuned();

  const std::vector<TunedEigen> tuned = tuned_eigen(ws);
  double scale = 0.0;
  for (const auto& t : tuned) scale = std::max(scale, std::abs(t.lambda));
  double dz_scale = 0.0;
  for (int i = 0; i < m; ++i) {
    dz_scale = std::max(dz_scale, ws.mass_deviation(i).norm() + ws.stiffness_deviation(i).norm());
  }

  // Persisting tuned modes: per cluster, the null space of [dM P^T X; dK P^T X].
  struct Persisting {
    cd lambda;
    std::vector<int> members;
    Eigen::MatrixXcd coefficients;  // k x p
  };
  std::vector<Persisting> persisting;
  std::vector<std::pair<cd, int>> deflated;
  std::vector<cd> starts;
  int persisting_count = 0;
  for (const auto& group : clusters(tuned, 1e-13 * scale)) {
    const int k = static_cast<int>(group.size());
    Eigen::MatrixXcd b(2 * m * d, k);
    for (int c = 0; c < k; ++c) {
      const TunedEigen& t = tuned[group[c]];
      for (int i = 0; i < m; ++i) {
        const Eigen::VectorXcd x = t.v * dft_phase(set[i], t.r, n);
        b.block(2 * i * d, c, d, 1) = ws.mass_deviation(i) * x;
        b.block((2 * i + 1) * d, c, d, 1) = ws.stiffness_deviation(i).cwiseProduct(x);
      }
    }
    int p = 0;
    Eigen::MatrixXcd null_space;
    if (m == 0) {
      p = k;
      null_space = Eigen::MatrixXcd::Identity(k, k);
    } else {
      const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(b, Eigen::ComputeFullV);
      int rank = 0;
      for (Eigen::Index j = 0; j < svd.singularValues().size(); ++j) {
        if (svd.singularValues()(j) > 1e-12 * dz_scale) ++rank;
      }
      p = k - rank;
      if (p > 0) null_space = svd.matrixV().rightCols(p);
    }
    if (p > 0) {
      persisting.push_back({tuned[group[0]].lambda, group, null_space});
      deflated.emplace_back(tuned[group[0]].lambda, p);
      persisting_count += p;
    }
    for (int c = 0; c < k - p; ++c) {
      const TunedEigen& t = tuned[group[c]];
      starts.push_back(t.lambda + t.first_order);
    }
  }

  // Distinct starting points: a deterministic tiny jitter (golden-angle spiral).
  const int roots = static_cast<int>(starts.size());
  for (int i = 0; i < roots; ++i) {
    starts[i] += 1e-9 * scale * std::polar(1.0, 2.399963229728653 * i);
  }

  std::vector<cd> poles;
  for (const auto& t : tuned) poles.push_back(t.lambda);
  Secular sec(ws, poles, deflated);
  std::vector<cd> z = starts;
  std::vector<bool> done(static_cast<std::size_t>(roots), false);
  std::vector<double> previous(static_cast<std::size_t>(roots),
                               std::numeric_limits<double>::infinity());
  const double tol = options.step_tolerance * scale;
  int sweeps = 0;
  bool converged = roots == 0;
  for (; sweeps < options.max_iterations && !converged; ++sweeps) {
    converged = true;
    for (int i = 0; i < roots; ++i) {
      if (done[i]) continue;
      cd h;
      if (!sec.log_derivative(z[i], &h)) {
        z[i] += 1e-12 * scale;  // landed on a tuned pole exactly: nudge
        converged = false;
        continue;
      }
      const cd newton = 1.0 / h;
      cd repulsion = 0.0;
      for (int j = 0; j < roots; ++j) {
        if (j != i) repulsion += 1.0 / (z[i] - z[j]);
      }
      const cd step = newton / (1.0 - newton * repulsion);
      if (std::isfinite(step.real()) && std::isfinite(step.imag())) z[i] -= step;
      const double size = std::abs(step);
      // Converged: below the tolerance, or at the rounding floor (a tiny step that no longer
      // shrinks: cubic convergence would have cut it by orders of magnitude).
      const bool floor = size <= 1e-13 * scale && size >= 0.3 * previous[i];
      if (size <= tol || floor || size == 0.0) {
        done[i] = true;
      } else {
        converged = false;
      }
      previous[i] = size;
    }
  }
  // Polish: one more sweep over every root (the ones frozen early included).
  for (int i = 0; i < roots && converged; ++i) {
    cd h;
    if (!sec.log_derivative(z[i], &h)) continue;
    const cd newton = 1.0 / h;
    cd repulsion = 0.0;
    for (int j = 0; j < roots; ++j) {
      if (j != i) repulsion += 1.0 / (z[i] - z[j]);
    }
    const cd step = newton / (1.0 - newton * repulsion);
    if (std::isfinite(step.real()) && std::isfinite(step.imag()) && std::abs(step) <= 1e3 * tol) {
      z[i] -= step;
    }
  }

  // Completeness: sum of all eigenvalues against trace(K^{-1}(M + A)).
  cd sum = 0.0;
  double abs_sum = 0.0;
  for (cd g : z) {
    sum += g;
    abs_sum += std::abs(g);
  }
  for (const auto& [l, count] : deflated) {
    sum += static_cast<double>(count) * l;
    abs_sum += count * std::abs(l);
  }
  const double trace_error = std::abs(sum - model.eigenvalue_sum()) / abs_sum;

  EigenResult result;
  double max_residual = 0.0;
  const double z_scale = [&] {
    double a = 0.0;
    for (int r = 0; r < n; ++r) a = std::max(a, model.aero().symbol_block(r).norm());
    double b = 0.0;
    for (int s = 0; s < n; ++s) {
      b = std::max(b, model.blade(s).mass.norm() + scale * model.blade(s).stiffness.norm());
    }
    return a + b;
  }();
  auto add_mode = [&](cd gamma, const Eigen::VectorXcd& x) {
    if (options.compute_modes) {
      Eigen::VectorXcd zx(model.size());
      model.apply(gamma, x, zx);
      max_residual = std::max(max_residual, zx.norm() / (z_scale * x.norm()));
      result.modes.push_back(detail::make_eigenmode(gamma, detail::unstack(x, n, model.dof()),
                                                    detail::waves_of(x, n, model.dof())));
    } else {
      Eigenmode mode;
      mode.gamma = gamma;
      mode.frequency = frequency_from_gamma(gamma);
      mode.dominant_r = -1;
      result.modes.push_back(std::move(mode));
    }
  };
  for (const auto& p : persisting) {
    for (Eigen::Index c = 0; c < p.coefficients.cols(); ++c) {
      Eigen::VectorXcd x = Eigen::VectorXcd::Zero(options.compute_modes ? model.size() : 0);
      if (options.compute_modes) {
        for (std::size_t j = 0; j < p.members.size(); ++j) {
          const TunedEigen& t = tuned[p.members[j]];
          for (int s = 0; s < n; ++s) {
            x.segment(s * d, d) += p.coefficients(j, c) * t.v * dft_phase(s, t.r, n);
          }
        }
      }
      add_mode(p.lambda, x);
    }
  }
  const detail::GreenPlans plans(n, d);
  for (int i = 0; i < roots; ++i) {
    Eigen::VectorXcd x;
    if (options.compute_modes) {
      // S(gamma) w = 0, X = T^{-1} P w.
      sec.evaluate(z[i]);
      // Null vector of the (numerically singular) S by inverse iteration, until ||S w|| is
      // at the rounding level of ||S|| (at most 8 steps; the SVD if the LU breaks down).
      const Eigen::MatrixXcd& s_mat = sec.s();
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(s_mat);
      const double s_norm = s_mat.norm();
      Eigen::VectorXcd w = Eigen::VectorXcd::Ones(m * d).normalized();
      for (int it = 0; it < 8; ++it) {
        w = lu.solve(w);
        if (!w.allFinite() || w.norm() == 0.0) {
          const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(s_mat, Eigen::ComputeFullV);
          w = svd.matrixV().col(svd.matrixV().cols() - 1);
          break;
        }
        w.normalize();
        if ((s_mat * w).norm() <= 8 * std::numeric_limits<double>::epsilon() * s_norm) break;
      }
      Eigen::VectorXcd pw = Eigen::VectorXcd::Zero(model.size());
      for (int j = 0; j < m; ++j) pw.segment(set[j] * d, d) = w.segment(j * d, d);
      detail::TunedGreen green(ws.tuned(), plans);
      green.evaluate(z[i], false);
      x.resize(model.size());
      green.apply_inverse(pw.data(), x.data());
    }
    add_mode(z[i], x);
  }
  detail::sort_least_stable_first(result.modes);

  if (summary != nullptr) {
    summary->converged = converged;
    summary->iterations = sweeps;
    summary->roots = n * d;
    summary->persisting = persisting_count;
    summary->mistuned_blades = m;
    summary->trace_error = trace_error;
    summary->complete = converged && trace_error <= options.trace_tolerance;
    summary->max_residual = max_residual;
  }
  return result;
}

}  // namespace bladerow
