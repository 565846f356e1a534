#include "flutter_engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/tuned.hpp"

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/flutter/k_grid.hpp"
#include "bladerow/flutter/root_locus.hpp"

namespace bladerow::cli {
namespace {

EigenResult solve_with(SolverMethod method, const BladeRow& row, const AeroTable& table) {
  switch (method) {
    case SolverMethod::Automatic:
      return is_tuned(row) ? eigen_tuned(row, table) : eigen_e_matrix(row, table);
    case SolverMethod::EMatrix:
      return eigen_e_matrix(row, table);
    case SolverMethod::Physical:
      return eigen_physical(row, table);
    case SolverMethod::Tuned:
      return eigen_tuned(row, table);
  }
  throw std::logic_error("unknown solver method");
}

std::string status_line(const FlutterOutcome& o, const KRange& range) {
  std::ostringstream s;
  s.precision(8);
  if (o.status == "flutter" || o.status == "not-converged") {
    s << o.status << ": k_F = " << o.k_F << ", V_F/(b omega0) = " << o.V_F
      << ", omega_F/omega0 = " << o.omega_F << ", dominant r = " << o.dominant_r;
  } else if (o.status == "stable-in-range") {
    s << "stable over k in [" << range.k_min << ", " << range.k_max << "]";
  } else {
    s << o.status << " (k in [" << range.k_min << ", " << range.k_max << "])";
  }
  return s.str();
}

}  // namespace

EigenBackend flutter_backend(SolverMethod method) {
  switch (method) {
    case SolverMethod::Automatic:
      return EigenBackend::Automatic;
    case SolverMethod::EMatrix:
      return EigenBackend::DenseEMatrix;
    case SolverMethod::Physical:
      return EigenBackend::DensePhysical;
    case SolverMethod::Tuned:
      return EigenBackend::Tuned;
  }
  return EigenBackend::Automatic;
}

std::string FlutterEngine::eigen_solver_name(SolverMethod method, const BladeRow& row) {
  switch (method) {
    case SolverMethod::Automatic:
      return is_tuned(row) ? "tuned" : "dense-e-matrix";
    case SolverMethod::EMatrix:
      return "dense-e-matrix";
    case SolverMethod::Physical:
      return "dense-physical";
    case SolverMethod::Tuned:
      return "tuned";
  }
  return "?";
}

// ---- the library's tracked root locus and flutter search -----------------------------------

struct FlutterEngine::Impl {
  Impl(const CascadeGeometry& g, int n, double a, const AeroOptions& o, SolverMethod m)
      : geometry(g), blades(n), axis(a), aero_options(o), cache(g, n, a, o), method(m) {}
  CascadeGeometry geometry;
  int blades;
  double axis;
  AeroOptions aero_options;
  AeroCache cache;  ///< direct tables ([modes], response)
  /// Per k range of a root locus / flutter search / sweep: tables from a Chebyshev interpolant
  /// in ln k (aero/aero_interpolant.hpp, relative error <= 1e-10), built once per range.
  std::map<std::pair<double, double>, std::unique_ptr<AeroCache>> interpolated;
  int interpolant_nodes = 0;
  double interpolant_seconds = 0.0;
  SolverMethod method;

  AeroCache& range_cache(const KRange& range) {
    auto& slot = interpolated[{range.k_min, range.k_max}];
    if (!slot) {
      const auto start = std::chrono::steady_clock::now();
      const auto interpolant = std::make_shared<AeroInterpolant>(
          geometry, blades, axis, range.k_min, range.k_max, aero_options);
      interpolant_nodes += interpolant->nodes();
      slot = std::make_unique<AeroCache>([interpolant](double k) { return interpolant->table(k); });
      interpolant_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return *slot;
  }

  RootLocusOptions locus_options(const KRange& range) const {
    RootLocusOptions o;
    o.k_min = range.k_min;
    o.k_max = range.k_max;
    o.k_points = range.k_points;
    o.spacing = range.logarithmic ? KSpacing::Logarithmic : KSpacing::Linear;
    const EigenBackend backend = flutter_backend(method);
    o.eigen = make_eigen_strategy(backend);
    return o;
  }
};

std::string FlutterEngine::backend_name() {
  return "library";
}
std::string FlutterEngine::backend_description() {
  return "bladerow::compute_root_locus / bladerow::find_flutter (lib/include/bladerow/flutter/): "
         "branches tracked by eigenvalue prediction and mode overlap with step halving, the "
         "critical onset crossing refined by Brent's method to |mu_bar| <= 1e-10";
}

FlutterEngine::FlutterEngine(const CascadeGeometry& geometry, int blades, double reference_axis,
                             const AeroOptions& options, SolverMethod method)
    : impl_(std::make_unique<Impl>(geometry, blades, reference_axis, options, method)) {}
FlutterEngine::~FlutterEngine() = default;

const AeroTable& FlutterEngine::table(double k) {
  return impl_->cache.table(k);
}
int FlutterEngine::aero_evaluations() const {
  return impl_->cache.evaluations() + impl_->interpolant_nodes;  // direct tables only
}
double FlutterEngine::aero_seconds() const {
  double t = impl_->cache.seconds() + impl_->interpolant_seconds;
  for (const auto& [range, cache] : impl_->interpolated) t += cache->seconds();
  return t;
}

Locus FlutterEngine::root_locus(const BladeRow& row, const KRange& range) {
  const RootLocusOptions options = impl_->locus_options(range);
  const RootLocus l = compute_root_locus(row, impl_->range_cache(range), options);
  Locus out;
  const EigenPath p = describe_eigen_path(row, options.eigen);
  out.path = p.path;
  out.groups = p.groups;
  out.k = l.k;
  out.branches = l.branches;
  out.eigen_solves = l.eigen_solves;
  out.points.resize(l.k.size());
  for (std::size_t i = 0; i < l.k.size(); ++i)
    for (const BranchPoint& p : l.points[i])
      out.points[i].push_back({p.gamma, p.frequency, p.dominant_r});
  return out;
}

FlutterOutcome FlutterEngine::flutter(const BladeRow& row, const KRange& range) {
  FlutterOptions o;
  o.locus = impl_->locus_options(range);
  o.refine_all = false;  // only the critical crossing is refined; the others are estimates
  const FlutterSummary s = find_flutter(row, impl_->range_cache(range), o);
  FlutterOutcome out;
  out.eigen_solves = s.eigen_solves;
  out.path = s.path;
  out.groups = s.groups;
  switch (s.status) {
    case FlutterStatus::Flutter:
      out.status = "flutter";
      break;
    case FlutterStatus::StableOverRange:
      out.status = "stable-in-range";
      break;
    default:
      out.status = ToString(s.status);
      break;
  }
  for (const FlutterCrossing& c : s.crossings)
    out.crossings.push_back({c.branch, c.direction == CrossingDirection::Onset, c.k, c.nu_bar,
                             c.speed, c.mu_bar, c.mode.dominant_r, c.converged});
  if ((s.status == FlutterStatus::Flutter || s.status == FlutterStatus::NotConverged) &&
      s.critical() != nullptr) {
    const FlutterCrossing& c = *s.critical();
    out.k_F = c.k;
    out.nu_F = c.nu_bar;
    out.V_F = c.speed;
    out.omega_F = c.omega_ratio();
    out.dominant_r = c.dominant_phases.empty() ? c.mode.dominant_r : c.dominant_phases.front().r;
    out.mode = c.mode;
    out.has_mode = true;
  }
  out.report = status_line(out, range);
  return out;
}

EigenResult FlutterEngine::eigen(const BladeRow& row, double k, std::string* used) {
  if (used) *used = eigen_solver_name(impl_->method, row);
  return solve_with(impl_->method, row, table(k));
}

}  // namespace bladerow::cli
