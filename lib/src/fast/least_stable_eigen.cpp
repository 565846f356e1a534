#include "bladerow/fast/least_stable_eigen.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "bladerow/fast/mistuned_eigen_operator.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/structure/random_normal.hpp"
#include "fast/arpack_shift_invert.hpp"
#include "fast/least_stable_bound.hpp"
#include "fast/least_stable_continuation.hpp"
#include "fast/wave_output.hpp"
#include "linalg/dense_eigen.hpp"
#include "solvers/mode_builder.hpp"
#include "solvers/model_blocks.hpp"
#include "structure/mean_blade.hpp"

namespace bladerow {

using cd = std::complex<double>;

std::string ToString(LeastStableMethod method) {
  switch (method) {
    case LeastStableMethod::Dense:
      return "dense";
    case LeastStableMethod::Continuation:
      return "continuation";
    case LeastStableMethod::ShiftInvertArnoldi:
      break;
  }
  return "shift-invert-arnoldi";
}

KrylovOptions eigen_krylov_defaults() {
  KrylovOptions k;
  k.gmres.tolerance = 1e-13;
  k.neighbours = 4;
  return k;
}

void LeastStableOptions::validate() const {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("LeastStableOptions: " + what);
  };
  if (count < 1) bad("count must be >= 1 (got " + std::to_string(count) + ")");
  if (search != 0 && search < count) bad("search must be 0 (automatic) or >= count");
  if (subspace != 0 && subspace < search + 2)
    bad("subspace must be 0 (automatic) or >= search + 2");
  if (!(tolerance > 0.0)) bad("tolerance must be > 0");
  if (max_restarts < 1) bad("max_restarts must be >= 1");
  if (max_shifts < 1) bad("max_shifts must be >= 1");
  if (coarse_waves < 0) bad("coarse_waves must be >= 0 (got " + std::to_string(coarse_waves) + ")");
  if (shift && !(std::isfinite(shift->real()) && std::isfinite(shift->imag()))) {
    bad("shift must be finite");
  }
  if (start.size() > 0 && !(start.allFinite() && start.norm() > 0.0)) {
    bad("start must be finite and non-zero (or empty)");
  }
  krylov.validate();
}

std::string LeastStableSummary::BriefReport() const {
  std::ostringstream os;
  os << ToString(method) << ": " << requested << " least stable of " << found
     << " found near sigma = " << shift << " (radius " << search_radius << "), " << operator_solves
     << " solves, " << gmres_iterations << " GMRES iterations, " << arnoldi_restarts
     << " restarts, " << shifts << " shifts (" << circulant_shifts << " circulant-, "
     << reduced_shifts << " reduced-preconditioned), max residual " << max_residual
     << ", Bauer-Fike rho " << inclusion_radius << ", mu_bar bound outside " << mu_bar_bound
     << (certified ? " (certified)" : " (not certified)");
  return os.str();
}

namespace {

// max of mu_bar over the closed disc D(c, rho) (harmonic: on the boundary), sampled with a
// Lipschitz margin; +inf when the disc reaches gamma = 0.
double max_mu_bar_on_disc(cd c, double rho) {
  if (rho >= 0.5 * std::abs(c)) return std::numeric_limits<double>::infinity();
  constexpr int kSamples = 64;
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kSamples; ++k) {
    best =
        std::max(best, frequency_from_gamma(c + std::polar(rho, 2.0 * M_PI * k / kSamples)).mu_bar);
  }
  const double lipschitz = 0.5 * std::pow(std::abs(c) - rho, -1.5);  // |d mu_bar / d gamma|
  return best + lipschitz * M_PI * rho / kSamples;
}

Eigenmode make_mode(const RowImpedance& model, cd gamma, const Eigen::VectorXcd& x) {
  return detail::make_eigenmode(gamma, detail::unstack(x, model.blades(), model.dof()),
                                detail::waves_of(x, model.blades(), model.dof()));
}

double operator_scale(const RowImpedance& model, double gamma_scale) {
  double a = 0.0, b = 0.0;
  for (int r = 0; r < model.blades(); ++r) a = std::max(a, model.aero().symbol_block(r).norm());
  for (int s = 0; s < model.blades(); ++s) {
    b = std::max(b, model.blade(s).mass.norm() + gamma_scale * model.blade(s).stiffness.norm());
  }
  return a + b;
}

// (gamma, x) and the preconditioner of the shift solve that found it.
struct Pair {
  cd first;
  Eigen::VectorXcd second;
  ShiftPreconditioner preconditioner = ShiftPreconditioner::Truncated;
};

bool less_stable_first(const Pair& a, const Pair& b) {
  const ComplexFrequency fa = frequency_from_gamma(a.first), fb = frequency_from_gamma(b.first);
  if (fa.mu_bar != fb.mu_bar) return fa.mu_bar > fb.mu_bar;
  return fa.nu_bar > fb.nu_bar;
}

// Every eigenpair by the dense eigen-solve of K^{-1}(M + A) (rows too small for Arnoldi),
// least stable first.
std::vector<Pair> dense_pairs(const RowImpedance& model) {
  const int n = static_cast<int>(model.size());
  Eigen::MatrixXcd h = model.to_dense(0.0);
  for (int i = 0; i < n; ++i) h.row(i) /= model.blade(i / model.dofs()).stiffness(i % model.dofs());
  const detail::DenseEigenDecomposition es =
      detail::dense_eigen(h, detail::EigenvectorSides::Right);
  std::vector<Pair> pairs;
  for (int j = 0; j < n; ++j) pairs.push_back({es.values(j), es.right.col(j)});
  std::stable_sort(pairs.begin(), pairs.end(), less_stable_first);
  return pairs;
}

// The shift-invert Arnoldi search of the header ("Shifts", "What is guaranteed"): runs at the
// first shifts, then further shifts while an uncovered tuned inclusion disc could hold an
// eigenvalue less stable than the count-th found; fills the summary's search fields.
class ShiftInvertSearch {
 public:
  ShiftInvertSearch(std::shared_ptr<const KrylovSolver> solver, const LeastStableOptions& options,
                    const std::vector<TunedMode>& tuned_modes, int search, double gamma_scale,
                    double spread, LeastStableSummary& s)
      : solver_(std::move(solver)),
        model_(solver_->model()),
        options_(options),
        tuned_modes_(tuned_modes),
        search_(search),
        gamma_scale_(gamma_scale),
        spread_(spread),
        s_(s) {}

  /// The least stable pairs found, sorted least stable first.
  std::vector<Pair> run() {
    const int n = static_cast<int>(model_.size());
    const bool provable = std::isfinite(s_.inclusion_radius);
    // Where unprovable (mistuned axes), the uncovered-disc search uses ||H - H_0|| estimated
    // without kappa(V) (a heuristic radius).
    const double radius_for_search = provable ? s_.inclusion_radius : spread_;
    shifts_ = first_shifts();
    s_.shift = shifts_.front();
    ncv_ = std::min(
        n, options_.subspace > 0 ? options_.subspace : std::max(3 * search_, search_ + 30));
    // The caller's start, else a deterministic one with every component non-zero.
    start_ = options_.start;
    if (start_.size() == 0) {
      start_.resize(n);
      const std::vector<double> z = standard_normal_sequence(12345, 2 * n);
      for (int i = 0; i < n; ++i) start_(i) = cd(z[2 * i], z[2 * i + 1]);
    }
    for (cd sigma : shifts_) run_shift(sigma);
    // Further shifts while a tuned inclusion disc outside every searched disc could hold an
    // eigenvalue less stable than the count-th found (the certification test).
    for (;;) {
      std::stable_sort(pairs_.begin(), pairs_.end(), less_stable_first);
      const double mu_star = static_cast<int>(pairs_.size()) >= options_.count
                                 ? frequency_from_gamma(pairs_[options_.count - 1].first).mu_bar
                                 : -std::numeric_limits<double>::infinity();
      double worst = -std::numeric_limits<double>::infinity();
      double best_new = -std::numeric_limits<double>::infinity();
      cd new_center = 0.0;
      for (const auto& t : tuned_modes_) {
        bool covered = false, explored = false;
        for (std::size_t j = 0; j < shifts_.size(); ++j) {
          const double dist = std::abs(t.gamma - shifts_[j]);
          covered = covered || dist + radius_for_search < radii_[j];
          explored = explored || dist < radii_[j];
        }
        if (covered) continue;
        const double bound = max_mu_bar_on_disc(t.gamma, radius_for_search);
        worst = std::max(worst, bound);
        // A new shift only where nothing has been searched yet (a shift inside a searched
        // disc would find the same eigenvalues again).
        if (!explored && bound >= mu_star && bound > best_new) {
          best_new = bound;
          new_center = t.gamma;
        }
      }
      s_.mu_bar_bound = provable ? worst : std::numeric_limits<double>::infinity();
      s_.certified =
          provable && static_cast<int>(pairs_.size()) >= options_.count && worst < mu_star;
      if (s_.certified || !std::isfinite(best_new) ||
          static_cast<int>(shifts_.size()) >= options_.max_shifts) {
        break;
      }
      shifts_.push_back(shift_at(new_center));
      run_shift(shifts_.back());
    }
    s_.shifts = static_cast<int>(shifts_.size());
    return std::move(pairs_);
  }

 private:
  // A shift is never put exactly on a tuned eigenvalue: a mistuned eigenvalue may sit within
  // rounding of it and make Z(sigma) numerically singular. It is moved towards less stable
  // (larger Im gamma) by 20 times the distance from lambda to its nearest distinct tuned
  // neighbour, at most a quarter of the perturbation estimate ||H - H_0||, at least
  // 1e-9 |lambda|. The local spacing matters at large N: a branch that mistuning hardly moves
  // (the bending modes of a row mistuned in omega_alpha) has N eigenvalues ~1/N apart, and a
  // shift ||H - H_0|| / 4 away from them sees hundreds at almost the same distance, so the
  // shift-invert Arnoldi iteration cannot separate the nearest ones (Rotor-12-like row, sigma =
  // 1 % on omega_alpha, N = 4096: no Ritz value converged in 300 restarts). Closer to the
  // branch's least stable end the nearest ones separate; much closer (half a spacing) Z(sigma)
  // is so nearly singular that the preconditioned GMRES solves stall. 20 spacings: N = 1024
  // 1.1 s instead of 4.0 s (same eigenvalues), N = 4096 27 s instead of no result.
  cd shift_at(cd lambda) const {
    double gap = std::numeric_limits<double>::infinity();
    for (const auto& t : tuned_modes_) {
      const double d = std::abs(t.gamma - lambda);
      if (d > 1e-12 * std::abs(lambda)) gap = std::min(gap, d);
    }
    const double offset =
        std::max(std::min(20.0 * gap, 0.25 * std::max(spread_, 1e-6 * std::abs(lambda))),
                 1e-9 * std::abs(lambda));
    return lambda + cd(0.0, offset);
  }

  // The given shift, or one per group of the `search` least stable tuned eigenvalues (greedy,
  // groups 0.2 |lambda| apart; e.g. the bending and the torsion branch of a coupled row).
 public:
  std::vector<cd> first_shifts() const {
    std::vector<cd> shifts;
    if (options_.shift) {
      shifts.push_back(*options_.shift);
    } else {
      for (int k = 0; k < std::min<int>(search_, static_cast<int>(tuned_modes_.size())); ++k) {
        const cd l = tuned_modes_[k].gamma;
        bool near = false;
        for (cd sh : shifts) near = near || std::abs(l - sh) <= 0.2 * std::abs(l);
        if (!near && static_cast<int>(shifts.size()) < options_.max_shifts) {
          shifts.push_back(shift_at(l));
        }
      }
    }
    if (shifts.empty()) shifts.push_back(shift_at(tuned_modes_.front().gamma));
    return shifts;
  }

 private:
  // One shift-invert run: the `search` eigenvalues nearest sigma, new ones added to the pairs.
  void run_shift(cd sigma) {
    const int n = static_cast<int>(model_.size());
    const MistunedEigenOperator op(solver_);
    const MistunedShiftSolver shift_solver =
        op.shift_solver(sigma, options_.preconditioner, options_.coarse_waves);
    const auto apply = [&](const cd* x, cd* y) {
      const Eigen::Map<const Eigen::VectorXcd> xin(x, n);
      Eigen::Map<Eigen::VectorXcd>(y, n) = shift_solver.solve(xin);
    };
    const detail::ArpackResult res = detail::arpack_shift_invert(
        n, search_, ncv_, sigma, apply, start_, options_.tolerance, options_.max_restarts);
    s_.operator_solves += shift_solver.operator_solves();
    s_.max_inner_residual = std::max(s_.max_inner_residual, shift_solver.worst_residual());
    s_.gmres_iterations += shift_solver.gmres_iterations();
    if (shift_solver.preconditioner() == ShiftPreconditioner::Circulant) ++s_.circulant_shifts;
    if (shift_solver.preconditioner() == ShiftPreconditioner::Reduced) ++s_.reduced_shifts;
    s_.arnoldi_restarts += res.restarts;
    double radius = 0.0;
    for (Eigen::Index j = 0; j < res.values.size(); ++j) {
      radius = std::max(radius, std::abs(res.values(j) - sigma));
      bool duplicate = false;
      for (const Pair& p : pairs_) {
        duplicate = duplicate || std::abs(p.first - res.values(j)) <= 1e-9 * gamma_scale_;
      }
      if (!duplicate) {
        pairs_.push_back({res.values(j), res.vectors.col(j), shift_solver.preconditioner()});
      }
    }
    radii_.push_back(radius);
    s_.search_radius = std::max(s_.search_radius, radius);
  }

  std::shared_ptr<const KrylovSolver> solver_;
  const RowImpedance& model_;
  const LeastStableOptions& options_;
  const std::vector<TunedMode>& tuned_modes_;
  int search_;
  double gamma_scale_, spread_;
  LeastStableSummary& s_;
  int ncv_ = 0;
  Eigen::VectorXcd start_;
  std::vector<cd> shifts_;
  std::vector<double> radii_;
  std::vector<Pair> pairs_;
};

// The count least stable of `pairs` (sorted least stable first) as modes, their worst
// residual ||Z(gamma) x|| / (z_scale ||x||), and the 2 count least stable as the pool.
EigenResult package(const RowImpedance& model, const std::vector<Pair>& pairs, int count,
                    double z_scale, LeastStableSummary& s, LeastStablePool* pool) {
  const int n = static_cast<int>(model.size());
  s.found = static_cast<int>(pairs.size());
  const int keep = std::min(count, static_cast<int>(pairs.size()));
  EigenResult result;
  Eigen::VectorXcd zx(n);
  for (int i = 0; i < keep; ++i) {
    model.apply(pairs[i].first, pairs[i].second, zx);
    s.max_residual = std::max(s.max_residual, zx.norm() / (z_scale * pairs[i].second.norm()));
    result.modes.push_back(make_mode(model, pairs[i].first, pairs[i].second));
  }
  if (keep < count) s.certified = false;
  if (pool != nullptr) {
    const int kept = std::min(2 * count, static_cast<int>(pairs.size()));
    pool->gamma.resize(kept);
    pool->vectors.resize(n, kept);
    pool->preconditioner.clear();
    for (int i = 0; i < kept; ++i) {
      pool->gamma(i) = pairs[i].first;
      pool->vectors.col(i) = pairs[i].second / pairs[i].second.norm();
      pool->preconditioner.push_back(pairs[i].preconditioner);
    }
  }
  return result;
}

}  // namespace

EigenResult least_stable_eigen(const BladeRow& row, const AeroTable& table,
                               const LeastStableOptions& options, LeastStableSummary* summary,
                               LeastStablePool* pool) {
  options.validate();
  auto solver = std::make_shared<const KrylovSolver>(row, table, options.krylov);
  const RowImpedance& model = solver->model();
  const int n = static_cast<int>(model.size());
  if (options.count > n) {
    throw std::invalid_argument("least_stable_eigen: count = " + std::to_string(options.count) +
                                " exceeds the N d = " + std::to_string(n) + " eigenvalues");
  }
  if (options.start.size() > 0 && options.start.size() != n) {
    throw std::invalid_argument("least_stable_eigen: start has length " +
                                std::to_string(options.start.size()) +
                                ", not N d = " + std::to_string(n));
  }

  // Tuned spectrum of the mean blade: the shift and the Bauer-Fike discs.
  BladeRow mean_row = make_tuned_row(row.size(), detail::mean_blade(row), row.dof);
  mean_row.omega0 = model.omega0();
  const TunedSymbol tuned(mean_row, table);
  const std::vector<TunedMode> tuned_modes = tuned.eigen();  // least stable first
  double gamma_scale = 0.0;
  for (const auto& t : tuned_modes) gamma_scale = std::max(gamma_scale, std::abs(t.gamma));
  const double z_scale = operator_scale(model, gamma_scale);

  LeastStableSummary s;
  s.requested = options.count;
  const int search = std::min(
      options.search > 0 ? options.search : std::max(2 * options.count, options.count + 10), n - 2);
  s.inclusion_radius = detail::bauer_fike_radius(model, tuned);
  ShiftInvertSearch arnoldi(solver, options, tuned_modes, search, gamma_scale,
                            detail::perturbation_estimate(model, tuned), s);
  std::vector<Pair> pairs;
  if (search < options.count || n < 4) {
    s.method = LeastStableMethod::Dense;
    const std::vector<cd> shifts = arnoldi.first_shifts();  // reported, not used
    s.shift = shifts.front();
    s.shifts = static_cast<int>(shifts.size());
    pairs = dense_pairs(model);
    s.inclusion_radius = 0.0;
    s.mu_bar_bound = -std::numeric_limits<double>::infinity();
    s.certified = true;
  } else {
    s.method = LeastStableMethod::ShiftInvertArnoldi;
    pairs = arnoldi.run();
  }
  EigenResult result = package(model, pairs, options.count, z_scale, s, pool);
  if (summary != nullptr) *summary = s;
  return result;
}

std::optional<EigenResult> least_stable_continue(const BladeRow& row, const AeroTable& table,
                                                 const LeastStablePool& previous,
                                                 const LeastStableOptions& options,
                                                 LeastStableSummary* summary,
                                                 LeastStablePool* pool) {
  options.validate();
  if (previous.size() < options.count ||
      previous.preconditioner.size() != static_cast<std::size_t>(previous.size())) {
    return std::nullopt;
  }
  auto solver = std::make_shared<const KrylovSolver>(row, table, options.krylov);
  const RowImpedance& model = solver->model();
  if (previous.vectors.rows() != static_cast<Eigen::Index>(model.size())) return std::nullopt;
  constexpr int kMaxSweeps = 4;
  const detail::ContinuedPairs c =
      detail::continue_pairs(solver, previous, options.tolerance, options.coarse_waves, kMaxSweeps);
  LeastStableSummary s;
  s.method = LeastStableMethod::Continuation;
  s.requested = options.count;
  s.operator_solves = c.operator_solves;
  s.gmres_iterations = c.gmres_iterations;
  s.shifts = c.shifts;
  s.circulant_shifts = c.circulant_shifts;
  s.sweeps = c.sweeps;
  s.max_inner_residual = c.max_inner_residual;
  s.inclusion_radius = std::numeric_limits<double>::infinity();
  s.mu_bar_bound = std::numeric_limits<double>::infinity();
  s.certified = false;  // nothing is proven about eigenvalues outside the pool
  if (summary != nullptr) *summary = s;
  if (!c.converged) return std::nullopt;
  std::vector<Pair> pairs;
  for (int j = 0; j < c.pool.size(); ++j) {
    pairs.push_back({c.pool.gamma(j), c.pool.vectors.col(j), c.pool.preconditioner[j]});
  }
  std::stable_sort(pairs.begin(), pairs.end(), less_stable_first);
  s.shift = pairs.front().first;
  double gamma_scale = 0.0;
  for (const Pair& p : pairs) gamma_scale = std::max(gamma_scale, std::abs(p.first));
  EigenResult result =
      package(model, pairs, options.count, operator_scale(model, gamma_scale), s, pool);
  s.certified = false;
  if (summary != nullptr) *summary = s;
  return result;
}

}  // namespace bladerow
