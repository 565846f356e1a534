#pragma once
// Restarted GMRES (Saad & Schultz 1986) with right preconditioning, for complex systems
// A x = b given only the products y = A v and y = M^{-1} v.
//
// Right preconditioning solves A M^{-1} u = b and returns x = M^{-1} u, so the residual that
// GMRES minimises over each Krylov space is the true residual b - A x of the original system
// (no preconditioned norm enters the stopping test). Arnoldi uses classical Gram-Schmidt
// written as two matrix-vector products (half the memory traffic of modified Gram-Schmidt,
// which matters at N ~ 1e6), re-orthogonalised once when the new vector lost more than
// 1 - 1/sqrt(2) of its norm (Daniel, Gragg, Kaufman & Stewart 1976; "twice is enough");
// the small least-squares problem is solved by Givens rotations. After every cycle (and at the end)
// the residual is recomputed as
// ||b - A x|| from scratch; the solve is Converged when that true relative residual is
// <= tolerance (the rotation estimate is only used to end a cycle early).
#include <Eigen/Core>
#include <functional>
#include <string>

namespace bladerow {

struct GmresOptions {
  int restart = 40;          ///< Krylov dimension per cycle, >= 1
  int max_iterations = 400;  ///< total matrix-vector products, >= 1
  /// Stop when ||b - A x|| <= tolerance ||b|| (true residual), 0 < tolerance < 1.
  double tolerance = 1e-12;

  /// Throws std::invalid_argument naming the field and its admissible range.
  void validate() const;
};

enum class GmresStatus { Converged, MaxIterations, Stagnated };
/// "converged", "max-iterations", "stagnated".
std::string ToString(GmresStatus status);

struct GmresSummary {
  GmresStatus status = GmresStatus::MaxIterations;
  int iterations = 0;              ///< products with A (= with M^{-1})
  int cycles = 0;                  ///< restart cycles started
  double relative_residual = 0.0;  ///< ||b - A x|| / ||b||, recomputed at the end

  bool converged() const { return status == GmresStatus::Converged; }
  std::string BriefReport() const;
};

/// y = Op x; x and y never alias.
using VectorMap = std::function<void(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                     Eigen::Ref<Eigen::VectorXcd> y)>;

/// Solves A x = b with right preconditioner M^{-1} (pass an empty function for none). `x`
/// holds the initial guess on entry (e.g. zero, or the previous frequency's solution).
/// b = 0 gives x = 0 and Converged.
GmresSummary gmres(const VectorMap& apply_a, const VectorMap& apply_m_inverse,
                   const Eigen::Ref<const Eigen::VectorXcd>& b, Eigen::Ref<Eigen::VectorXcd> x,
                   const GmresOptions& options = {});

}  // namespace bladerow
