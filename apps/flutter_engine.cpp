#include "flutter_engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/subsonic_source.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "bladerow/analysis.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/tuned.hpp"

#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/flutter/k_grid.hpp"
#include "bladerow/flutter/root_locus.hpp"

namespace bladerow::cli {
namespace {

/// All modes at k by the eigen-solver of `method` (case.hpp eigen_method): automatic is the
/// tuned per-r blocks for a tuned row, else the dense E-matrix form.
EigenResult solve_with(Method method, const BladeRow& row, const AeroTable& table) {
  switch (eigen_method(method)) {
    case Method::DenseEMatrix:
      return eigen_e_matrix(row, table);
    case Method::DensePhysical:
      return eigen_physical(row, table);
    case Method::Tuned:
      return eigen_tuned(row, table);
    default:
      return is_tuned(row) ? eigen_tuned(row, table) : eigen_e_matrix(row, table);
  }
}

}  // namespace

std::string FlutterEngine::eigen_solver_name(Method method, const BladeRow& row) {
  const Method m = eigen_method(method);
  if (m == Method::Automatic) return is_tuned(row) ? "tuned" : "dense-e-matrix";
  return ToString(m);
}

// ---- the library's tracked root locus and flutter search -----------------------------------

struct FlutterEngine::Impl {
  Impl(const CascadeGeometry& g, int n, double a, const AeroOptions& o, Method m,
       std::optional<double> mach)
      : geometry(g),
        blades(n),
        axis(a),
        aero_options(o),
        cache(mach ? AeroCache(subsonic_aero(g, n, a, *mach, subsonic_options(o)))
                   : AeroCache(g, n, a, o)),
        method(m),
        subsonic(mach.has_value()),
        mach_number(mach.value_or(0.0)) {}
  static SubsonicOptions subsonic_options(const AeroOptions& o) {
    SubsonicOptions s;
    s.terms = o.terms;
    return s;
  }
  CascadeGeometry geometry;
  int blades;
  double axis;
  AeroOptions aero_options;
  AeroCache cache;  ///< direct tables ([modes], response)
  /// Per k range of a root locus / flutter search / sweep (subsonic: the direct tables of
  /// `cache` with the range's resonances as breakpoints; Whitehead: a Chebyshev interpolant
  /// in ln k (aero/aero_interpolant.hpp, relative error <= 1e-10), built once per range, as the
  /// façade's user-table source (tables about `axis`; the solvers move them to each blade's).
  std::map<std::pair<double, double>, AeroSource> interpolated;
  int interpolant_nodes = 0;
  double interpolant_seconds = 0.0;
  std::shared_ptr<double> interpolated_seconds = std::make_shared<double>(0.0);
  Method method;
  bool subsonic;  ///< the direct subsonic tables of `cache` for every range
  double mach_number;

  AeroSource& range_source(const KRange& range) {
    const std::pair<double, double> key{range.k_min, range.k_max};
    auto it = interpolated.find(key);
    if (subsonic && it == interpolated.end()) {
      // The direct tables of `cache`, with the range's acoustic resonances as breakpoints of
      // the searches' k grid (AeroSource::breakpoints, flutter/k_grid.hpp).
      AeroCache* tables = &cache;
      it = interpolated
               .emplace(key,
                        AeroSource::tables([tables](double k) { return tables->table(k); },
                                           "subsonic (direct tables)",
                                           row_resonant_frequencies(geometry, blades, mach_number,
                                                                    range.k_min, range.k_max)))
               .first;
    }
    if (it == interpolated.end()) {
      const auto start = std::chrono::steady_clock::now();
      const auto interpolant = std::make_shared<AeroInterpolant>(
          geometry, blades, axis, range.k_min, range.k_max, aero_options);
      interpolant_nodes += interpolant->nodes();
      const std::shared_ptr<double> seconds = interpolated_seconds;
      AeroSource source = AeroSource::tables(
          [interpolant, seconds](double k) {
            const auto t0 = std::chrono::steady_clock::now();
            AeroTable table = interpolant->table(k);
            *seconds +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return table;
          },
          "whitehead (interpolated in ln k)");
      it = interpolated.emplace(key, std::move(source)).first;
      interpolant_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return it->second;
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
                             const AeroOptions& options, Method method,
                             std::optional<double> subsonic_mach)
    : impl_(std::make_unique<Impl>(geometry, blades, reference_axis, options, method,
                                   subsonic_mach)) {}
FlutterEngine::~FlutterEngine() = default;

const AeroTable& FlutterEngine::table(double k) {
  return impl_->cache.table(k);
}
int FlutterEngine::aero_evaluations() const {
  return impl_->cache.evaluations() + impl_->interpolant_nodes;  // direct tables only
}
double FlutterEngine::aero_seconds() const {
  return impl_->cache.seconds() + impl_->interpolant_seconds + *impl_->interpolated_seconds;
}

RootLocus FlutterEngine::root_locus(const BladeRow& row, const KRange& range, EigenPath& path) {
  RootLocusOptions o;
  o.k_min = range.k_min;
  o.k_max = range.k_max;
  o.k_points = range.k_points;
  o.spacing = range.logarithmic ? KSpacing::Logarithmic : KSpacing::Linear;
  o.eigen = make_eigen_strategy(*eigen_backend(eigen_method(impl_->method)));
  path = describe_eigen_path(row, o.eigen);
  AeroSource& source = impl_->range_source(range);
  o.breakpoints = source.breakpoints(row.size(), range.k_min, range.k_max);
  AeroCache& tables =
      source.flutter_tables(row.size(), row.blades.front().a, range.k_min, range.k_max);
  return compute_root_locus(row, tables, o);
}

AnalysisOptions FlutterEngine::search_options(Method method) {
  AnalysisOptions options;
  options.method = eigen_method(method);
  options.flutter.refine_all = false;  // only the critical crossing; the others are estimates
  return options;
}

namespace {

FlutterSummary search_or_throw(Problem& problem, const AnalysisOptions& options) {
  FlutterResult result = solve_flutter(problem, options);
  switch (result.status) {
    case Status::Converged:
    case Status::Uncertified:   // FlutterSummary::certified says so (least-stable path)
    case Status::NotConverged:  // FlutterStatus::NotConverged, written as such
      return *result.search;
    case Status::InvalidInput:
      throw std::invalid_argument(result.message);
    default:
      throw std::runtime_error(result.message);
  }
}

}  // namespace

FlutterSummary FlutterEngine::flutter(const BladeRow& row, const KRange& range) {
  Problem problem(row, impl_->range_source(range));
  problem.k_range = flutter_range(range);
  return search_or_throw(problem, search_options(impl_->method));
}

FlutterSummary FlutterEngine::flutter(const BladeRow& row, const KRange& range,
                                      const AeroSource& source) const {
  Problem problem(row, source);
  problem.k_range = flutter_range(range);
  return search_or_throw(problem, search_options(impl_->method));
}

EigenResult FlutterEngine::eigen(const BladeRow& row, double k, std::string* used) {
  if (used) *used = eigen_solver_name(impl_->method, row);
  return solve_with(impl_->method, row, table(k));
}

}  // namespace bladerow::cli
