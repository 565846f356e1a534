#include "analysis_paths.hpp"

#include "flutter_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace bladerow::cli {
namespace {

constexpr double kComplexBytes = 16.0;
constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

double unknowns(int blades, DofModel dof) {
  return static_cast<double>(blades) * dofs_per_blade(dof);
}

/// The eigen-solver of [flutter], [rootlocus], [sweep] and all-modes [modes] is the tuned one.
bool tuned_eigen(const RunSpec& run, const BladeRow& row) {
  return run.solver == Method::Tuned || (run.solver == Method::Automatic && is_tuned(row));
}

std::string needs(double bytes, const SolverSpec& s) {
  return "needs about " + format_bytes(bytes) + ", more than the memory limit of " +
         format_bytes(s.memory_limit_gib * kGiB) + " (solver.memory_limit_gib)";
}

}  // namespace

// From the peak resident set of `bladerow run` at N d = 1024 (torsion-only, mistuned): the
// dense E-matrix eigen-solve with vectors 198 MB = the modes (75 MB) + 7.4 n x n complex
// matrices (counted as 9); the dense E-matrix response 173 MB = 10.3 matrices (counted as 11:
// the system, its LU, the E-matrix products); the Schur sweep H, T, U and work (counted as 5).
double dense_eigen_bytes(int blades, DofModel dof) {
  const double n = unknowns(blades, dof);
  return 9.0 * kComplexBytes * n * n + modes_bytes(blades, n);
}

double dense_response_bytes(int blades, DofModel dof) {
  const double n = unknowns(blades, dof);
  return 11.0 * kComplexBytes * n * n;
}

double schur_sweep_bytes(int blades, DofModel dof) {
  const double n = unknowns(blades, dof);
  return 5.0 * kComplexBytes * n * n;
}

double modes_bytes(int blades, double modes) {
  // blades (N x 2) and waves (N x 2) complex, wave_content N doubles, per mode.
  return modes * (4.0 * kComplexBytes + 8.0) * blades;
}

std::string format_bytes(double bytes) {
  char buf[64];
  if (bytes >= kGiB)
    std::snprintf(buf, sizeof buf, "%.3g GiB", bytes / kGiB);
  else
    std::snprintf(buf, sizeof buf, "%.3g MiB", bytes / (1024.0 * 1024.0));
  return buf;
}

std::vector<PathProblem> check_paths(const RunSpec& run, const BladeRow& row) {
  std::vector<PathProblem> out;
  const SolverSpec& spec = run.solver_spec;
  const std::string method = "'" + spec.method + "'";
  const bool eigen_searches = run.flutter || run.rootlocus || run.sweep;

  // A forced library path must serve every analysis of the case.
  const std::optional<SolverChoice> forced = forced_path(run.solver);
  if (forced) {
    const SolverChoice f = *forced;
    const bool response_or_modes_only = f == SolverChoice::Woodbury || f == SolverChoice::Krylov ||
                                        f == SolverChoice::Schur || f == SolverChoice::Truncated;
    if (response_or_modes_only && eigen_searches) {
      const char* which = run.flutter ? "[flutter]" : run.rootlocus ? "[rootlocus]" : "[sweep]";
      out.push_back({"solver.method",
                     method + " serves [response] and [modes] only; " + which +
                         " solves every eigenvalue at each k: use automatic, e-matrix, physical, "
                         "dense or tuned"});
    }
    if ((f == SolverChoice::Schur || f == SolverChoice::Truncated) && run.modes)
      out.push_back({"solver.method", method + " is a forced-response path and does not serve "
                                               "[modes]: use automatic, dense, tuned, woodbury, or "
                                               "krylov with modes.count"});
    if (f == SolverChoice::Krylov && run.modes && !run.modes->count)
      out.push_back({"solver.method",
                     "'krylov' finds the least stable modes, not all of them: set modes.count, "
                     "or use automatic for every mode"});
    if (f == SolverChoice::Woodbury && !has_common_elastic_axis(row) && (run.modes || run.response))
      out.push_back({"solver.method",
                     "'woodbury' needs one elastic axis for every blade (mistuned axes mistune "
                     "the aerodynamics, which is then not a low-rank correction): use automatic, "
                     "krylov, schur or dense"});
  }

  const double limit = spec.memory_limit_gib * kGiB;
  const int n_blades = run.blades;
  const double n = unknowns(n_blades, run.dof);
  const std::string size = "N d = " + std::to_string(static_cast<long long>(n));

  if (run.modes) {
    const bool count = run.modes->count.has_value();
    const bool forced_dense = is_dense_method(run.solver);
    double bytes = 0.0;
    std::string what;
    if (!count) {
      if (tuned_eigen(run, row) || run.solver == Method::Woodbury) {
        bytes = modes_bytes(n_blades, n);
        what = "[modes] without count keeps all " + size + " modes of " + std::to_string(n_blades) +
               " blades";
      } else {
        bytes = dense_eigen_bytes(n_blades, run.dof);
        what = "[modes] without count solves all " + size + " modes by a dense eigen-solve";
      }
      what += ": " + needs(bytes, spec) + "; set modes.count for the least stable modes";
    } else if (forced_dense) {
      bytes = dense_eigen_bytes(n_blades, run.dof);
      what = "[modes] with solver.method " + method + " is a dense eigen-solve of " + size + ": " +
             needs(bytes, spec) + "; use automatic (shift-invert Arnoldi)";
    } else if (run.solver == Method::Woodbury) {
      bytes = modes_bytes(n_blades, n);
      what = "[modes] with solver.method 'woodbury' computes all " + size +
             " modes (secular equation): " + needs(bytes, spec) + "; use automatic or krylov";
    }
    if (bytes > limit) out.push_back({"modes", what});
  }

  if (run.response) {
    double bytes = 0.0;
    std::string what;
    if (is_dense_method(run.solver)) {
      bytes = std::max(dense_response_bytes(n_blades, run.dof),
                       run.response->refine ? dense_eigen_bytes(n_blades, run.dof) : 0.0);
      what = "[response] with solver.method " + method + " is a dense LU of " + size +
             (run.response->refine ? " (and a dense eigen-solve for the refinement)" : "") +
             " per frequency: " + needs(bytes, spec) + "; use automatic";
    } else if (run.solver == Method::Schur) {
      bytes = schur_sweep_bytes(n_blades, run.dof);
      what = "[response] with solver.method 'schur' is a dense Schur form of " + size + ": " +
             needs(bytes, spec) + "; use automatic or krylov";
    }
    if (bytes > limit) out.push_back({"response", what});
  }

  // The flutter search, root locus and sweeps: the library's eigen path for each row they
  // solve (flutter/eigen_strategy.hpp: tuned and periodic rows in small blocks, the
  // least-stable subset above N d = 512 under automatic); only the dense paths need memory.
  if (eigen_searches) {
    const EigenStrategy strategy = make_eigen_strategy(*eigen_backend(eigen_method(run.solver)));
    std::vector<BladeRow> rows{row};
    if (run.sweep) {
      for (double v : run.sweep->values) {
        try {
          rows.push_back(sweep_row(run, run.sweep->parameter, v));
        } catch (const std::invalid_argument&) {
          // An inadmissible sweep is reported by the sweep's own checks.
        }
      }
    }
    bool dense = false;
    for (const BladeRow& r : rows) {
      try {
        const std::string path = describe_eigen_path(r, strategy).path;
        dense = dense || path == "dense-physical" || path == "dense-e-matrix";
      } catch (const std::invalid_argument&) {
        // A forced path that does not apply is reported by the solver.method checks.
      }
    }
    const double bytes = dense ? dense_eigen_bytes(n_blades, run.dof) : 0.0;
    if (bytes > limit) {
      const char* key = run.flutter ? "flutter" : run.rootlocus ? "rootlocus" : "sweep";
      out.push_back({key, std::string("[") + key +
                              "] solves every eigenvalue at each k by a dense eigen-solve of " +
                              size + ": " + needs(bytes, spec)});
    }
  }
  return out;
}

}  // namespace bladerow::cli
