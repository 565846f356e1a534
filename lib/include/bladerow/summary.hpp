#pragma once
// What every façade analysis (analysis.hpp) returns besides its numbers: how it terminated,
// a one-line message, and which path ran. Nothing fails silently: every exception of the
// layers below is caught into `status` + `message` (the façade calls do not throw):
//
//   exception (layers below)                                    status
//   std::invalid_argument, std::out_of_range, std::domain_error  InvalidInput (the field named)
//   SingularSystemError (operators/singular_system_error.hpp)   Singular
//   std::bad_alloc, std::length_error                           OutOfMemory
//   any other std::exception (LAPACK / ARPACK failures, ...)    Failed
//   anything else                                               Failed ("unknown exception")
//
// and the outcomes the layers report in their return values:
//   Converged     every iterative part met its tolerance and every check passed; for the
//                 flutter search this includes "stable over the range" and the other
//                 FlutterStatus outcomes that are results, not failures (FlutterResult::search).
//   NotConverged  an iteration missed its tolerance: a crossing's Brent refinement
//                 (FlutterStatus::NotConverged), GMRES (max-iterations / stagnated), the
//                 secular equation (not converged or incomplete), shift-invert Arnoldi
//                 returning fewer modes than asked. The numbers are there but not to be used.
//   Uncertified   the numbers are exact to their tolerance, but a claim about the whole
//                 spectrum is not proven: a least-stable subset without its Bauer-Fike
//                 certificate (no less stable mode elsewhere), a flutter search on the
//                 least-stable path with uncertified k's (a branch outside the tracked set
//                 could cross), or the Truncated response (an approximation, residual in the
//                 message). Usable, with that caveat.
#include <string>

#include "bladerow/method.hpp"

namespace bladerow {

enum class Status {
  Converged,
  NotConverged,
  Uncertified,
  InvalidInput,
  Singular,
  OutOfMemory,
  Failed
};
/// "converged", "not-converged", "uncertified", "invalid-input", "singular", "out-of-memory",
/// "failed".
std::string ToString(Status status);

struct Summary {
  Status status = Status::Failed;
  /// One line: the result in brief, or what went wrong (for InvalidInput the field and its
  /// admissible range, as the validating layer wrote it).
  std::string message;
  Method requested = Method::Automatic;  ///< options.method
  /// The method that ran (Automatic resolved through method.hpp's table); `requested` when the
  /// call failed before a path was chosen.
  Method method = Method::Automatic;
  /// The running layer's own name for the path: FlutterSummary::path ("tuned", "periodic",
  /// "dense-physical", "dense-e-matrix", "least-stable"), ToString(SolverChoice) ("dense",
  /// "woodbury", "krylov", ...), "dense-e-matrix" or "periodic". Empty before a path was chosen.
  std::string path;
  std::string reason;    ///< why this path: choose_solver's reason, "forced", ...
  double seconds = 0.0;  ///< wall time of the call

  /// Converged or Uncertified: the result fields hold a solution (see the table above).
  bool IsSolutionUsable() const {
    return status == Status::Converged || status == Status::Uncertified;
  }
  /// "<status> [<method> via <path>]: <message> (<seconds> s)"; " via <path>" only where the
  /// path's name differs from the method's.
  std::string BriefReport() const;
};

}  // namespace bladerow
