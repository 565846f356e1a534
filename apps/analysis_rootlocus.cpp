// [rootlocus]: every eigenvalue branch over a k range, tracked continuously (the library's
// compute_root_locus through flutter_engine.hpp). Writes eigenvalues.csv (eigen_table.hpp),
// mode = tracked branch.
#include "analysis_registry.hpp"
#include "case_schema.hpp"
#include "eigen_table.hpp"

namespace bladerow::cli {
namespace {

void read(Reader& r, const Scope& s, RunSpec& run, bool& ok) {
  ok &= read_k_range_analysis(r, s, run.rootlocus);
}

std::string run(const AnalysisContext& ctx, JsonWriter& j) {
  ctx.progress.stage(stage_prefix(ctx.run) + "root locus");
  const KRange& range = ctx.run.rootlocus->range;
  EigenPath path;
  const RootLocus locus = ctx.engine.root_locus(ctx.row, range, path);
  ctx.progress.advance(range.k_points);
  CsvWriter eig(table_path(ctx.dir, "eigenvalues.csv"), eigen_table_columns());
  for (std::size_t i = 0; i < locus.k.size(); ++i)
    for (int b = 0; b < locus.branches; ++b) {
      const BranchPoint& p = locus.points[i][static_cast<std::size_t>(b)];
      add_eigen_row(eig, locus.k[i], b, p.gamma, p.frequency, p.dominant_r);
    }
  eig.close();
  j.begin_object("rootlocus");
  j.value("k_min", range.k_min).value("k_max", range.k_max).value("k_points", range.k_points);
  j.value("spacing", range.logarithmic ? "logarithmic" : "linear");
  j.value("k_values", static_cast<long>(locus.k.size())).value("branches", locus.branches);
  j.value("eigen_solves", locus.eigen_solves);
  j.value("mode_column", "branch index (tracked from k_max down, continuous in k)");
  j.value("solver", path.path).value("blocks", path.groups);
  j.value("tracking", FlutterEngine::backend_name());
  tables_json(j, rootlocus_analysis().tables);
  j.end_object();
  return "";
}

double units(const RunSpec& run) {
  return run.rootlocus->range.k_points;
}

bool present(const RunSpec& run) {
  return run.rootlocus.has_value();
}

}  // namespace

const Analysis& rootlocus_analysis() {
  // eigenvalues.csv is described by [modes] (modes_analysis()).
  static const Analysis a{"rootlocus", {"eigenvalues.csv"}, present, read, units, run, nullptr,
                          nullptr};
  return a;
}

}  // namespace bladerow::cli
