#pragma once
// detail: the cascade pressure problem split into what depends on beta only (CascadePhase,
// built once per interblade phase angle) and what depends on k only (FrequencyTerms, built
// once per reduced frequency), so that one (k, beta) costs a few dot products.
//
// The problem (cascade_pressure.hpp, docs/aero.md): on the collocation grid,
//   (B0 - c 1 u^T) q = r,   c = i k e^{ik},
// B0 = B0(beta) the steady row operator (k-independent), u = u(k, beta) the upstream
// functional U[p] = u^T q, and every right-hand side a combination r = sum_j a_j(k) e_j of the
// three k-independent vectors e_0 = 1, e_1 = x, e_2 = x^2 (the heave, pitch and gust upwash
// w~ of cascade_pressure.cpp). With z_j = B0^{-1} e_j and gamma_j = u^T z_j, the
// Sherman-Morrison identity gives
//   q = sum_j a_j z_j + c t z_0,    t = (sum_j a_j gamma_j) / (1 - c gamma_0),
// and the force integrals F = int p dx = (pi/M) 1^T q, X = int p x dx = (pi/M) x^T q are the
// same combinations of F_j = (pi/M) 1^T z_j, X_j = (pi/M) x^T z_j. 1 - c gamma_0 =
// det(B)/det(B0) vanishes only where the unsteady problem itself is singular.
//
// gamma_j = U[z_j] is the upstream integral of the induced velocity of the pressure z_j, which
// is a k-independent function: with the near rule's nodes x_i (upstream_rule.hpp)
//   gamma_j = u_iso^T z_j                                         isolated blade (Glauert)
//           + (pi/M) sum_i w_i e^{i k x_i} V_j(x_i)               near region, V_j = K_reg z_j
//           + (pi/M) (i/2) e^{ikX} sum_m [ -i P_jm/(k d + beta + 2 pi m)
//                                          + i Q_jm/(k conj(d) + beta - 2 pi m) ]   far series
//           - (pi/M) sum_q z_jq e^{i k x_q} E1(i k (x_q - X))/(2 pi)             isolated tail
// (RowKernel::far_upstream_block; (ik + lambda_m) d = i (k d + beta + 2 pi m)), with the
// k-independent moments P_jm = sum_q z_jq e^{lambda_m (X - x_q)}, Q_jm likewise with mu_m.
// V_j, P_jm, Q_jm and z_j belong to CascadePhase; u_iso, the tail and e^{i k x_i} w_i do not
// depend on beta and belong to FrequencyTerms.
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "aero/collocation_grid.hpp"
#include "aero/row_kernel.hpp"
#include "aero/upstream_rule.hpp"
#include "bladerow/aero/coefficients.hpp"

namespace bladerow::detail {

/// Force integrals F = int p dx, X = int p x dx of the three canonical problems (index 0 heave
/// h/b = 1 positive down, 1 pitch alpha = 1 about mid-chord, 2 unit gust w/V = 1).
struct CanonicalForces {
  Eigen::Vector3cd F = Eigen::Vector3cd::Zero();
  Eigen::Vector3cd X = Eigen::Vector3cd::Zero();
};

/// Kaza & Kielb eq. (8)-(9) coefficients about axis a from the canonical force integrals:
/// l = -(1/(pi k^2)) int p [1 or (x - a)] dx per unit h/b, alpha, w/V (pitch about a = pitch
/// about mid-chord plus a heave of -a alpha).
AeroCoefficients coefficients_from_forces(const CanonicalForces& forces, double k,
                                          double elastic_axis);

/// The k-dependent, beta-independent terms of gamma_j on one grid and near rule.
class FrequencyTerms {
 public:
  FrequencyTerms(const CollocationGrid& grid, const UpstreamRule& rule, double k);

  double k() const { return k_; }
  int terms() const { return static_cast<int>(point_.size()); }
  int near_nodes() const { return static_cast<int>(near_.size()); }
  double near_start() const { return X_; }

  /// Nodal weights on q: u_iso minus the isolated tail.
  const Eigen::VectorXcd& point() const { return point_; }
  /// (pi/M) w_i e^{i k x_i} on the near nodes.
  const Eigen::VectorXcd& near() const { return near_; }
  /// (pi/M) (i/2) e^{ikX}.
  cdouble far_factor() const { return far_factor_; }

 private:
  double k_, X_;
  Eigen::VectorXcd point_, near_;
  cdouble far_factor_;
};

/// The beta-dependent, k-independent part of the cascade problem for one phase angle.
/// The beta-independent kernel pairs of a row on one grid and near rule: the steady operator's
/// (nodes x nodes) and the near region's (near nodes x nodes), for CascadePhase.
/// The far series' step e^{2 pi i (X - x_q)/d} at each node q (it does not depend on beta).
struct FarSteps {
  std::vector<double> re, im;
  FarSteps(const CollocationGrid& grid, const RowKernel& kernel, double X);
};

struct CascadePairs {
  CascadePairs(const CollocationGrid& grid, const RowKernel& kernel, const UpstreamRule& rule);
  RowKernelPairs steady, near;
  FarSteps far;
};

class CascadePhase {
 public:
  CascadePhase(const CollocationGrid& grid, const RowKernel& kernel, const UpstreamRule& rule);
  /// The same from the row's kept pairs (built from a kernel of the same gap and stagger).
  CascadePhase(const CollocationGrid& grid, const RowKernel& kernel, const UpstreamRule& rule,
               const CascadePairs& pairs);
  /// The same with the kernel's PhasePoints at the grid nodes and the near nodes given (a row
  /// builds them by products, for_each_row_phase).
  CascadePhase(const CollocationGrid& grid, const RowKernel& kernel, const UpstreamRule& rule,
               const CascadePairs& pairs, const PhasePoints& nodes, const PhasePoints& upstream);

  /// Force integrals at the k of `terms` (same grid size and near rule as the constructor's;
  /// std::logic_error otherwise).
  CanonicalForces forces(const FrequencyTerms& terms) const;

  int terms() const { return static_cast<int>(z_.rows()); }

  /// The phase `beta` (in (0, 2 pi)) = 2 pi - this one's, on the same grid and rule. For real
  /// Delta, conj f_beta(z) = f_{2 pi - beta}(conj z) (row_kernel.hpp) gives K_{2 pi - beta}(Delta)
  /// = conj K_beta(Delta), so B0(2 pi - beta) = conj B0(beta) (the isolated part is real) and z_j,
  /// F_j, X_j and V_j are the conjugates of this phase's (e_j real); the far moments depend on beta
  /// through lambda_m, mu_m, which map onto this phase's mu_{m+1}, lambda_{m-1} (P'_m =
  /// conj Q_{m+1}, Q'_m = conj P_{m-1}): no LU, no kernel block, no exponential.
  CascadePhase mirrored(const CollocationGrid& grid, double beta) const;

 private:
  CascadePhase() = default;
  // From B0 and the near kernel block: z, the force integrals, V and the far moments.
  // (`nodes`: this beta's PhasePoints at the grid nodes, or null to compute the far factors.)
  void solve(const CollocationGrid& grid, const Eigen::MatrixXcd& b0, const Eigen::MatrixXcd& near,
             const FarSteps* steps = nullptr, const PhasePoints* nodes = nullptr);
  void far_moments(const CollocationGrid& grid, const FarSteps* steps, const PhasePoints* nodes);

  double beta_ = 0.0, X_ = 0.0;
  cdouble d_;
  Eigen::MatrixXcd z_;       // M x 3: B0^{-1} [1, x, x^2]
  Eigen::Vector3cd F_, Xm_;  // force integrals of z_j
  Eigen::MatrixXcd V_;       // near nodes x 3: regular induced velocity of z_j
  Eigen::MatrixXcd P_, Q_;   // far moments, m_max + 1 and m_max + 2 rows (Q_ row 0 unused)
};

/// Every phase beta_r = 2 pi r / N of a row (r = 0 .. N - 1, gap in semichords, stagger in
/// rad), handed to visit(r, phase) one at a time: r <= N/2 built, N - r mirrored from it
/// (CascadePhase::mirrored) right after. At most two phases are alive at once, so a table
/// at one k allocates a few small blocks, not the whole row's phases (whose release and
/// regrowth of the heap cost a third of the time, measured).
void for_each_row_phase(const CollocationGrid& grid, double gap_semichords, double stagger,
                        int blades, const UpstreamRule& rule,
                        const std::function<void(int, const CascadePhase&)>& visit);

/// All of them, in the order of r (an interpolant keeps them for every k).
std::vector<CascadePhase> row_phases(const CollocationGrid& grid, double gap_semichords,
                                     double stagger, int blades, const UpstreamRule& rule);

}  // namespace bladerow::detail
