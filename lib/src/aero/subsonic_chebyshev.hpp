#pragma once
// detail: complex Chebyshev series on a symmetric interval [-L, L], for the smooth parts of the
// subsonic cascade kernel (subsonic_kernel.hpp): sampled at the n Chebyshev-Gauss points
// t_j = L cos((j + 1/2) pi / n) (n even: t = 0 is never a node), turned into coefficients
// f(t) = sum_k c_k T_k(t / L), integrated term by term and evaluated by Clenshaw's recurrence.
#include <complex>
#include <vector>

namespace bladerow::detail {

class ChebSeries {
 public:
  ChebSeries() = default;
  /// The nodes of an n-point series on [-L, L] (n >= 2).
  static std::vector<double> nodes(int n, double L);
  /// Interpolant of the values at nodes(values.size(), L).
  ChebSeries(const std::vector<std::complex<double>>& values, double L);

  std::complex<double> operator()(double t) const;
  /// The antiderivative that vanishes at t = t0.
  ChebSeries integral(double t0 = 0.0) const;
  /// Drops the trailing coefficients below tol times the largest one (keeps at least 2).
  void chop(double tol);
  int size() const { return static_cast<int>(c_.size()); }
  double half_length() const { return L_; }
  /// c_k of f(t) = sum_k c_k T_k(t / L).
  const std::vector<std::complex<double>>& coefficients() const { return c_; }

 private:
  std::vector<std::complex<double>> c_;
  double L_ = 1.0;
};

}  // namespace bladerow::detail

namespace bladerow::detail {

/// A piecewise Chebyshev series on [-L, L]: `panels` equal panels (odd, so that t = 0 is the
/// middle of the central panel and never a node), each with its own series (an even number of
/// nodes, per panel).
/// For the other blades' kernel of the subsonic cascade (subsonic_system.cpp), whose nearest
/// singularities lie a distance Y off the real axis: one series on [-2, 2] needs ~36/ln(rho)
/// terms (rho the Bernstein parameter of the whole interval, close to 1 for small Y), a panel of
/// half-width h ~ Y/2 about 25, so evaluating it at the M^2 node pairs costs ~8x less.
class PanelSeries {
 public:
  PanelSeries() = default;
  /// The nodes, panel after panel (panel p on [-L + 2 h p, -L + 2 h (p + 1)], h = L / panels,
  /// panels = counts.size(), odd), counts[p] (even, >= 2) on panel p.
  static std::vector<double> nodes(const std::vector<int>& counts, double L);
  /// Interpolant of the values at nodes(counts, L).
  PanelSeries(const std::vector<std::complex<double>>& values, const std::vector<int>& counts,
              double L);

  std::complex<double> operator()(double t) const;
  /// The continuous antiderivative that vanishes at t = -L.
  PanelSeries integral() const;
  int panels() const { return static_cast<int>(series_.size()); }
  /// The panel that operator() uses at t, and t's coordinate in it (the series' argument).
  int panel_of(double t) const;
  double local(double t, int panel) const { return t + L_ - h_ * (2 * panel + 1); }
  /// Panel p's series (on [-h, h], local coordinate) and the constant added to it.
  const ChebSeries& series(int p) const { return series_[p]; }
  std::complex<double> offset(int p) const { return offset_[p]; }

 private:
  std::vector<ChebSeries> series_;            // each on [-h, h] in the panel's local coordinate
  std::vector<std::complex<double>> offset_;  // added to panel p's series (integral())
  double L_ = 1.0, h_ = 1.0;
};

/// A PanelSeries' values at a fixed list of points as products with kept Chebyshev values:
/// rho(t) = sum_k c_pk T_k(u) + offset_p on the panel p of t (PanelSeries::panel_of, u = its
/// local coordinate over h), so per panel a real matrix (its points x terms) times the series'
/// coefficients instead of a Clenshaw recurrence per point and series (the same sum to
/// rounding). For the integrals (PanelSeries::integral) of series on `counts`: counts[p] + 1
/// terms on panel p.
class PanelBasis {
 public:
  PanelBasis() = default;
  PanelBasis(const std::vector<int>& counts, double L, const std::vector<double>& points);
  /// rho at the points, in their order (std::logic_error for a series of another layout).
  void values(const PanelSeries& rho, std::vector<std::complex<double>>& out) const;

 private:
  std::vector<int> rows_;                // points per panel
  std::vector<std::vector<double>> T_;   // panel p: column-major rows_[p] x (counts[p] + 1)
  std::vector<std::vector<int>> index_;  // panel p: the points' positions in the list
  std::size_t points_ = 0;
};

}  // namespace bladerow::detail
