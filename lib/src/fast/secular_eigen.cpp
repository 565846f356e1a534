#include "bladerow/fast/secular_eigen.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "bladerow/fast/woodbury_solver.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "fast/block_kernels.hpp"
#include "fast/secular_function.hpp"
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

struct TunedEigen {
  int r = 0;
  cd lambda;
  Eigen::VectorXcd v;  // right vector of (B_r - lambda K_0)
  cd first_order = 0.0;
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

// max_k |lambda_k|: the scale of the step tolerances and of the start jitter.
double eigenvalue_scale(const std::vector<TunedEigen>& tuned) {
  double scale = 0.0;
  for (const auto& t : tuned) scale = std::max(scale, std::abs(t.lambda));
  return scale;
}

// max_i ||dM_i|| + ||dK_i|| over the mistuned blades: the scale of the null-space rank test.
double deviation_scale(const WoodburySolver& ws) {
  double dz_scale = 0.0;
  for (int i = 0; i < ws.mistuned_count(); ++i) {
    dz_scale = std::max(dz_scale, ws.mass_deviation(i).norm() + ws.stiffness_deviation(i).norm());
  }
  return dz_scale;
}

// A tuned eigenvalue that survives the mistuning exactly, with the combinations of its
// cluster's tuned vectors that do.
struct Persisting {
  cd lambda;
  std::vector<int> members;
  Eigen::MatrixXcd coefficients;  // k x p
};

// The tuned spectrum split into the persisting modes (deflated from p exactly) and the starts
// of the Aberth iteration for the others.
struct TunedSplit {
  std::vector<Persisting> persisting;
  std::vector<std::pair<cd, int>> deflated;
  std::vector<cd> starts;
  int persisting_count = 0;
};

// Persisting tuned modes of one cluster (k members): the null space of [dM P^T X; dK P^T X],
// k x p (empty when p = 0; every combination when the row is tuned).
Eigen::MatrixXcd persisting_combinations(const WoodburySolver& ws,
                                         const std::vector<TunedEigen>& tuned,
                                         const std::vector<int>& group, double dz_scale) {
  const int n = ws.model().blades(), d = ws.model().dofs(), m = ws.mistuned_count();
  const std::vector<int>& set = ws.mistuned();
  const int k = static_cast<int>(group.size());
  if (m == 0) return Eigen::MatrixXcd::Identity(k, k);
  Eigen::MatrixXcd b(2 * m * d, k);
  for (int c = 0; c < k; ++c) {
    const TunedEigen& t = tuned[group[c]];
    for (int i = 0; i < m; ++i) {
      const Eigen::VectorXcd x = t.v * dft_phase(set[i], t.r, n);
      b.block(2 * i * d, c, d, 1) = ws.mass_deviation(i) * x;
      b.block((2 * i + 1) * d, c, d, 1) = ws.stiffness_deviation(i).cwiseProduct(x);
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(b, Eigen::ComputeFullV);
  int rank = 0;
  for (Eigen::Index j = 0; j < svd.singularValues().size(); ++j) {
    if (svd.singularValues()(j) > 1e-12 * dz_scale) ++rank;
  }
  const int p = k - rank;
  if (p <= 0) return Eigen::MatrixXcd();
  return svd.matrixV().rightCols(p);
}

TunedSplit split_tuned(const WoodburySolver& ws, const std::vector<TunedEigen>& tuned,
                       double scale) {
  const double dz_scale = deviation_scale(ws);
  TunedSplit out;
  for (const auto& group : clusters(tuned, 1e-13 * scale)) {
    const int k = static_cast<int>(group.size());
    Eigen::MatrixXcd null_space = persisting_combinations(ws, tuned, group, dz_scale);
    const int p = static_cast<int>(null_space.cols());
    if (p > 0) {
      out.persisting.push_back({tuned[group[0]].lambda, group, std::move(null_space)});
      out.deflated.emplace_back(tuned[group[0]].lambda, p);
      out.persisting_count += p;
    }
    for (int c = 0; c < k - p; ++c) {
      const TunedEigen& t = tuned[group[c]];
      out.starts.push_back(t.lambda + t.first_order);
    }
  }
  // Distinct starting points: a deterministic tiny jitter (golden-angle spiral).
  const int roots = static_cast<int>(out.starts.size());
  for (int i = 0; i < roots; ++i) {
    out.starts[i] += 1e-9 * scale * std::polar(1.0, 2.399963229728653 * i);
  }
  return out;
}

// The Aberth step of root i from h = p'/p at z[i]: Newton's correction with the repulsion of
// every other current approximation.
cd aberth_step(const std::vector<cd>& z, int i, cd h) {
  const cd newton = 1.0 / h;
  cd repulsion = 0.0;
  for (int j = 0; j < static_cast<int>(z.size()); ++j) {
    if (j != i) repulsion += 1.0 / (z[i] - z[j]);
  }
  return newton / (1.0 - newton * repulsion);
}

struct AberthOutcome {
  std::vector<cd> roots;
  int sweeps = 0;
  bool converged = false;
};

// Ehrlich-Aberth sweeps (Gauss-Seidel order) from `starts` until every root has converged or
// max_iterations, then one polishing sweep.
AberthOutcome aberth_roots(detail::SecularFunction& sec, std::vector<cd> starts, double scale,
                           const SecularEigenOptions& options) {
  AberthOutcome out;
  std::vector<cd>& z = out.roots;
  z = std::move(starts);
  const int roots = static_cast<int>(z.size());
  std::vector<bool> done(static_cast<std::size_t>(roots), false);
  std::vector<double> previous(static_cast<std::size_t>(roots),
                               std::numeric_limits<double>::infinity());
  const double tol = options.step_tolerance * scale;
  bool converged = roots == 0;
  int sweeps = 0;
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
      const cd step = aberth_step(z, i, h);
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
    const cd step = aberth_step(z, i, h);
    if (std::isfinite(step.real()) && std::isfinite(step.imag()) && std::abs(step) <= 1e3 * tol) {
      z[i] -= step;
    }
  }
  out.sweeps = sweeps;
  out.converged = converged;
  return out;
}

// Completeness: sum of all eigenvalues against trace(K^{-1}(M + A)), relative to sum |gamma|.
double trace_error(const std::vector<cd>& z, const std::vector<std::pair<cd, int>>& deflated,
                   const RowImpedance& model) {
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
  return std::abs(sum - model.eigenvalue_sum()) / abs_sum;
}

// ||Z||_est of the mode residuals: max_r ||A_r|| + max_s (||M_s|| + scale ||K_s||).
double impedance_scale(const RowImpedance& model, double scale) {
  const int n = model.blades();
  double a = 0.0;
  for (int r = 0; r < n; ++r) a = std::max(a, model.aero().symbol_block(r).norm());
  double b = 0.0;
  for (int s = 0; s < n; ++s) {
    b = std::max(b, model.blade(s).mass.norm() + scale * model.blade(s).stiffness.norm());
  }
  return a + b;
}

// The modes as they are found; with compute_modes each one's shape and residual
// ||Z(gamma) X|| / (||Z||_est ||X||), otherwise the eigenvalue only.
class ModeSink {
 public:
  ModeSink(const RowImpedance& model, bool compute_modes, double z_scale)
      : model_(model), compute_modes_(compute_modes), z_scale_(z_scale) {}

  void add(cd gamma, const Eigen::VectorXcd& x) {
    const int n = model_.blades();
    if (compute_modes_) {
      Eigen::VectorXcd zx(model_.size());
      model_.apply(gamma, x, zx);
      max_residual_ = std::max(max_residual_, zx.norm() / (z_scale_ * x.norm()));
      result_.modes.push_back(detail::make_eigenmode(gamma, detail::unstack(x, n, model_.dof()),
                                                     detail::waves_of(x, n, model_.dof())));
    } else {
      Eigenmode mode;
      mode.gamma = gamma;
      mode.frequency = frequency_from_gamma(gamma);
      mode.dominant_r = -1;
      result_.modes.push_back(std::move(mode));
    }
  }

  EigenResult& result() { return result_; }
  double max_residual() const { return max_residual_; }

 private:
  const RowImpedance& model_;
  bool compute_modes_;
  double z_scale_;
  EigenResult result_;
  double max_residual_ = 0.0;
};

// Column c of a persisting cluster's combinations as a row vector: X_s = sum_j c_j v_j
// e^{i beta_{r_j} s} over the cluster's tuned members.
Eigen::VectorXcd persisting_mode(const Persisting& p, Eigen::Index c,
                                 const std::vector<TunedEigen>& tuned, const RowImpedance& model) {
  const int n = model.blades(), d = model.dofs();
  Eigen::VectorXcd x = Eigen::VectorXcd::Zero(model.size());
  for (std::size_t j = 0; j < p.members.size(); ++j) {
    const TunedEigen& t = tuned[p.members[j]];
    for (int s = 0; s < n; ++s) {
      x.segment(s * d, d) += p.coefficients(j, c) * t.v * dft_phase(s, t.r, n);
    }
  }
  return x;
}

// The mode of a secular root gamma: S(gamma) w = 0, X = T^{-1} P w.
Eigen::VectorXcd secular_mode(detail::SecularFunction& sec, const WoodburySolver& ws,
                              const detail::GreenPlans& plans, cd gamma) {
  const RowImpedance& model = ws.model();
  const int d = model.dofs(), m = ws.mistuned_count();
  const std::vector<int>& set = ws.mistuned();
  sec.evaluate(gamma);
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
  green.evaluate(gamma, false);
  Eigen::VectorXcd x(model.size());
  green.apply_inverse(pw.data(), x.data());
  return x;
}

}  // namespace

EigenResult eigen_secular(const BladeRow& row, const AeroTable& table,
                          const SecularEigenOptions& options, SecularEigenSummary* summary) {
  options.validate();
  WoodburyOptions wo;
  wo.reference = options.reference;
  const WoodburySolver ws(row, table, wo);
  const RowImpedance& model = ws.model();
  const int n = model.blades(), d = model.dofs();

  const std::vector<TunedEigen> tuned = tuned_eigen(ws);
  const double scale = eigenvalue_scale(tuned);
  const TunedSplit split = split_tuned(ws, tuned, scale);

  std::vector<cd> poles;
  for (const auto& t : tuned) poles.push_back(t.lambda);
  detail::SecularFunction sec(ws, poles, split.deflated);
  const AberthOutcome aberth = aberth_roots(sec, split.starts, scale, options);
  const std::vector<cd>& z = aberth.roots;
  const double trace_err = trace_error(z, split.deflated, model);

  ModeSink sink(model, options.compute_modes, impedance_scale(model, scale));
  for (const auto& p : split.persisting) {
    for (Eigen::Index c = 0; c < p.coefficients.cols(); ++c) {
      if (options.compute_modes) {
        sink.add(p.lambda, persisting_mode(p, c, tuned, model));
      } else {
        sink.add(p.lambda, Eigen::VectorXcd());
      }
    }
  }
  const detail::GreenPlans plans(n, d);
  for (std::size_t i = 0; i < z.size(); ++i) {
    Eigen::VectorXcd x;
    if (options.compute_modes) x = secular_mode(sec, ws, plans, z[i]);
    sink.add(z[i], x);
  }
  EigenResult result = std::move(sink.result());
  detail::sort_least_stable_first(result.modes);

  if (summary != nullptr) {
    summary->converged = aberth.converged;
    summary->iterations = aberth.sweeps;
    summary->roots = n * d;
    summary->persisting = split.persisting_count;
    summary->mistuned_blades = ws.mistuned_count();
    summary->trace_error = trace_err;
    summary->complete = aberth.converged && trace_err <= options.trace_tolerance;
    summary->max_residual = sink.max_residual();
  }
  return result;
}

}  // namespace bladerow
