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

/// s_q = sum_{k<n} (cr_k + i ci_k) T_k(u_q) for q < count (count a multiple of kChebBlock), by
/// T_k's three-term recurrence run alongside the sum, kChebBlock points at a time (vectorised
/// across the points, nothing kept per point): the sum of a kept T_k(u_q) table, or of
/// Clenshaw's recurrence, to rounding. n >= 1.
constexpr int kChebBlock = 12;
void chebyshev_sums(const double* u, int count, const double* cr, const double* ci, int n,
                    double* sr, double* si);

/// PanelSeries(values, counts, L).integral() in flat arrays (no allocation once sized): the
/// continuous antiderivative, vanishing at -L, of the piecewise interpolant of values at
/// PanelSeries::nodes(counts, L). Panel p: counts[p] + 1 coefficients (split re, im) from
/// start[p], in its local coordinate over h = L / panels, plus offset[p].
struct PanelIntegral {
  std::vector<int> start;
  std::vector<double> re, im;
  std::vector<std::complex<double>> offset;
  void assign(const std::complex<double>* values, const std::vector<int>& counts, double L);
};

/// A fixed list of points grouped by the panel of a layout (counts, L) that PanelSeries::panel_of
/// gives them, in the panel's local coordinate u = (t - centre) / h (padded per panel to
/// kChebBlock): values() = the PanelIntegral at the points by chebyshev_sums, in their order.
class PanelPoints {
 public:
  PanelPoints() = default;
  PanelPoints(const std::vector<int>& counts, double L, const std::vector<double>& points);
  /// std::logic_error for a PanelIntegral of another layout.
  void values(const PanelIntegral& rho, std::complex<double>* out) const;
  std::size_t size() const { return points_; }

 private:
  std::vector<int> counts_;
  std::vector<int> begin_;  // panel p's points at begin_[p] .. begin_[p + 1] (padded)
  std::vector<double> u_;   // local coordinates (padding 0)
  std::vector<int> index_;  // position in the list, -1 for padding
  std::size_t points_ = 0;
};

}  // namespace bladerow::detail
