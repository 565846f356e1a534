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

#include <Eigen/Core>

namespace bladerow::detail {

using cdouble = std::complex<double>;

class RowKernel {
 public:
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

  static constexpr int kTaylorTerms = 34;
  static const std::array<cdouble, kTaylorTerms + 1>& bernoulli_series();
  double gap_, stagger_, beta_;
  cdouble d_, dbar_;
  double far_distance_;
  std::array<cdouble, kTaylorTerms> taylor_{};  // f(z) - 1/z = sum_n taylor_[n] z^n, |z| < 1
};

}  // namespace bladerow::detail
