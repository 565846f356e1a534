// solve_flutter: find_flutter on the problem's tables with the method's EigenBackend.
#include <string>

#include "bladerow/analysis.hpp"
#include "facade/checks.hpp"
#include "flutter/spectral_model.hpp"

namespace bladerow {
namespace {

/// Why EigenBackend::Automatic took `path` for `row` (its rule, eigen_strategy.hpp).
std::string automatic_reason(const BladeRow& row, const std::string& path) {
  const int unknowns = row.size() * dofs_per_blade(row.dof);
  if (path == "tuned") return "automatic: tuned row (N blocks of d)";
  if (path == "periodic") {
    return "automatic: blades repeat with period P = " +
           std::to_string(detail::mistuning_period(row)) + " < N";
  }
  const std::string size = "N d = " + std::to_string(unknowns);
  if (path == "dense-physical") return "automatic: no period below N, " + size + " <= 512";
  if (path == "secular") {
    return "automatic: no period below N, " + size + " > 512, " +
           std::to_string(detail::mistuned_blade_count(row)) +
           " mistuned blade(s) (every eigenvalue by the secular equation)";
  }
  return "automatic: no period below N, " + size + " > 512 (a least-stable subset)";
}

}  // namespace

std::optional<double> FlutterResult::flutter_speed() const {
  if (!IsSolutionUsable() || search.critical() == nullptr) return std::nullopt;
  return search.critical()->speed;
}

FlutterResult solve_flutter(Problem& problem, const AnalysisOptions& options) {
  FlutterResult out;
  out.requested = out.method = options.method;
  detail::guarded(out, [&] {
    detail::require(detail::row_and_source_error(problem));
    detail::require(detail::k_range_error(problem.k_range));
    detail::require_serves(options.method, AnalysisKind::Flutter);
    const BladeRow& row = problem.row;
    FlutterOptions o = options.flutter;
    o.locus.k_min = problem.k_range.k_min;
    o.locus.k_max = problem.k_range.k_max;
    o.locus.k_points = problem.k_range.points;
    o.locus.spacing = problem.k_range.spacing;
    o.locus.eigen = make_eigen_strategy(*eigen_backend(options.method));
    AeroCache& aero =
        problem.aero.flutter_tables(row.size(), row.blades.front().a, o.locus.k_min, o.locus.k_max);
    out.search = find_flutter(row, aero, o);
    out.path = out.search.path;
    out.method = method_of(EigenBackendFromString(out.search.path));
    out.reason = options.method == Method::Automatic ? automatic_reason(row, out.path) : "forced";
    out.message = out.search.BriefReport();
    if (out.search.status == FlutterStatus::NotConverged) {
      out.status = Status::NotConverged;
    } else if (!out.search.certified) {
      out.status = Status::Uncertified;
    } else {
      out.status = Status::Converged;
    }
  });
  return out;
}

}  // namespace bladerow
