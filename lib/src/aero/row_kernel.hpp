#pragma once
// detail: the upwash kernel of a row of phase-shifted vortices (one per blade).
//
// Blade n sits at complex offset n d, d = s (sin xi + i cos xi) (semichords). A unit clockwise
// point vortex at x' on every blade, with strength e^{i n beta} on blade n, induces on blade 0's
// chord line (y = 0) the normal velocity v(x) = K(x - x'), where for real Delta
//
//   K(Delta) = -(1/(4 pi)) [ f(Delta/d)/d + f(Delta/conj d)/conj d ],
//   f(z) = sum_n e^{i n beta}/(z - n) = 2 pi i e^{i beta z}/(e^{2 pi i z} - 1),  0 <= beta < 2 pi.
//
// (A single clockwise vortex induces v = -Re_s[1/(2 pi (z - z'))] with Re_s the *spatial* real
// part; writing Re_s w = (w + conj_s w)/2 before summing the phases keeps the spatial and the
// temporal imaginary units apart. The closed form of f is the sum that decays in both
// directions normal to the row for 0 < beta < 2 pi; at beta = 0 it is the one-sided limit
// beta -> 0+, which differs from the symmetric (cotangent) sum by a constant. A constant in the
// kernel multiplies the blade's total circulation, bound plus shed, which is zero, so the
// unsteady answer does not depend on that choice; see docs/aero.md.)
//
// K_reg = K + 1/(2 pi Delta) removes the blade's own (isolated) vortex; it is analytic on the
// real axis, its nearest singularities at the other blades, |Im| = s cos xi away.
#include <array>
#include <complex>
#include <vector>

#include <Eigen/Core>

namespace bladerow::detail {

using cdouble = std::complex<double>;

class RowKernel {
 public:
  static constexpr int kTaylorTerms = 34;  // terms kept of the Taylor series of f(z) - 1/z

  /// gap_semichords = s/b > 0, stagger [rad], beta [rad] (any value; reduced to [0, 2 pi)).
  RowKernel(double gap_semichords, double stagger, double beta);

  /// Full kernel K(Delta), Delta != 0.
  cdouble full(double delta) const;
  /// Regular part K(Delta) + 1/(2 pi Delta), valid at Delta = 0 too.
  cdouble regular(double delta) const;
  /// out(i, j) = K_reg(targets[i] - sources[j]) for whole blocks at once: the exponentials of
  /// the closed form factor into per-point terms (e^{i beta (x_t - x_s)/d} = e^{i beta x_t/d}
  /// e^{-i beta x_s/d}, likewise e^{2 pi i (x_t - x_s)/d}), so a pair costs a few complex
  /// multiplications and one division per row direction. Points must satisfy
  /// |x| cos(xi)/s < ~100 (no overflow of the per-point exponentials).
  void regular_block(const double* targets, int n_targets, const double* sources, int n_sources,
                     Eigen::MatrixXcd& out) const;
  /// int_{-inf}^{X} e^{i k x} K_reg(x - x') dx for x' - X >= far_min_distance(), k > 0:
  /// the exponential series of the row (term by term, Abel sense for the non-decaying beta = 0
  /// term) minus the isolated tail (1/(2 pi)) e^{i k x'} E1(i k (x' - X)).
  cdouble far_upstream_integral(double X, double x_source, double k) const;
  /// The same for many sources at once (per-term exponentials by recurrence in m).
  void far_upstream_block(double X, const double* sources, int n_sources, double k,
                          Eigen::VectorXcd& out) const;

  /// K_reg(delta) from its Taylor series in delta, for |delta| < 0.1 s (regular_block's rule
  /// for the number of terms).
  cdouble regular_near(double delta) const;
  /// The terms regular_near sums at delta, and the series' coefficients (of delta^n).
  int regular_near_terms(double delta) const;
  const std::array<cdouble, kTaylorTerms>& regular_series() const { return regular_taylor_; }

  /// Distance upstream beyond which far_upstream_integral's series converges quickly.
  double far_min_distance() const { return far_distance_; }
  double gap() const { return gap_; }
  double stagger() const { return stagger_; }
  double beta() const { return beta_; }
  cdouble offset() const { return d_; }

 private:
  cdouble f(cdouble z) const;                  // row sum, closed form, overflow-safe
  cdouble f_minus_pole(cdouble z) const;       // f(z) - 1/z, analytic at 0
  cdouble taylor(cdouble z) const;             // f(z) - 1/z by its series, |z| < kTaylorRadius
  cdouble taylor(cdouble z, int terms) const;  // the same, first `terms` terms

  static const std::array<cdouble, kTaylorTerms + 1>& bernoulli_series();
  double gap_, stagger_, beta_;
  cdouble d_, dbar_;
  double far_distance_;
  std::array<cdouble, kTaylorTerms> taylor_{};  // f(z) - 1/z = sum_n taylor_[n] z^n, |z| < 1
  // K_reg(Delta) = sum_n regular_taylor_[n] Delta^n for real Delta, |Delta| < s: both row
  // directions in one series, regular_taylor_[n] = -taylor_[n] Re(d^{-(n+1)})/(2 pi)
  // (d^{-(n+1)} + conj(d)^{-(n+1)} = 2 Re d^{-(n+1)}).
  std::array<cdouble, kTaylorTerms> regular_taylor_{};
};

/// The factors of one phase angle at a set of points x: m = e^{beta x cos(xi)/s} (and 1/m),
/// ph = e^{i beta x sin(xi)/s}, so that e^{i beta x/d} = m ph and e^{i beta x/conj d} = ph/m.
struct PhasePoints {
  Eigen::ArrayXd m, inv_m, ph_re, ph_im;
  PhasePoints(const RowKernel& kernel, const double* x, int n);
  /// The same for phase `beta` of a row of gap s (semichords) and stagger xi [rad].
  PhasePoints(double beta, double gap, double stagger, const double* x, int n);
};

/// K_reg of one row geometry on fixed target and source points, for many beta: what does not
/// depend on beta is kept. With Delta = x_t - x_s, cx = cos(xi)/s, sx = sin(xi)/s and
/// regular_block's B(x) = e^{2 pi i x/d}, D(x) = e^{2 pi i x/conj d}, its closed form is
///   K_reg = e^{i beta Delta sx} [ e^{beta Delta cx} rho1 + e^{-beta Delta cx} rho2 ] + 1/(2 pi
///   Delta), rho1 = c1 B_s/(B_s - B_t),  rho2 = c2 D_s/(D_s - D_t),  c1 = i/(2 d),  c2 = i/(2 conj
///   d),
/// because A_t/A_s = e^{i beta Delta/d} = e^{beta Delta (cx + i sx)} and C_t/C_s = e^{beta Delta
/// (-cx + i sx)}: rho1, rho2 and 1/(2 pi Delta) are kept per pair, and a phase angle costs ~20
/// flops a pair and no division. Pairs nearer than 0.1 s take RowKernel::regular_near (as in
/// regular_block). The magnitudes stay in range where regular_block's do (|x| cx < ~100).
class RowKernelPairs {
 public:
  RowKernelPairs(const RowKernel& kernel, const double* targets, int n_targets,
                 const double* sources, int n_sources);

  /// out(i, j) = K_reg(targets[i] - sources[j]) of `kernel` (same gap and stagger; any beta),
  /// with its PhasePoints at the targets and at the sources.
  void evaluate(const RowKernel& kernel, const PhasePoints& targets, const PhasePoints& sources,
                Eigen::MatrixXcd& out) const;
  /// out = K_reg z (n_targets x z.cols(), z.cols() <= 3) without forming K_reg: each source's
  /// column is applied as it is computed.
  void apply(const RowKernel& kernel, const PhasePoints& targets, const PhasePoints& sources,
             const Eigen::MatrixXcd& z, Eigen::MatrixXcd& out) const;

  int targets() const { return static_cast<int>(rho1_re_.rows()); }
  int sources() const { return static_cast<int>(rho1_re_.cols()); }

 private:
  // One source's column of the closed form (near pairs 0) into re, im (n_targets each).
  void column(int j, const PhasePoints& targets, const PhasePoints& sources, double* re,
              double* im) const;
  // The near pairs' values (regular_near), in near_index_'s order.
  void near_values(const RowKernel& kernel, std::vector<double>& re, std::vector<double>& im) const;

  Eigen::ArrayXXd rho1_re_, rho1_im_, rho2_re_, rho2_im_, pole_;  // 0 at the near pairs
  // The near pairs, by their number of Taylor terms, most first: their index in out, delta,
  // and near_count_[n] = how many have more than n terms (a prefix).
  std::vector<Eigen::Index> near_index_;
  std::vector<double> near_delta_;
  std::vector<int> near_count_;
};

}  // namespace bladerow::detail
