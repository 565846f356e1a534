// Frequency grids and peaks of a forced response (response_grid.hpp).
#include "response_grid.hpp"

#include <algorithm>
#include <cmath>

namespace bladerow::cli {
namespace {

void sort_unique(std::vector<double>& w) {
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
}

void write_rows(CsvWriter& csv, int R, double k, double omega, const Eigen::MatrixXcd& X) {
  for (Eigen::Index s = 0; s < X.rows(); ++s) {
    csv.add(R)
        .add(k)
        .add(omega)
        .add(static_cast<int>(s))
        .add(X(s, 0).real())
        .add(X(s, 0).imag())
        .add(X(s, 1).real())
        .add(X(s, 1).imag());
    csv.end_row();
  }
}

}  // namespace

std::vector<double> response_grid(const ResponseAnalysis& a,
                                  const std::vector<ComplexFrequency>& modes) {
  std::vector<double> w;
  for (int i = 0; i < a.points; ++i)
    w.push_back(a.omega_min + (a.omega_max - a.omega_min) * i / (a.points - 1.0));
  w.back() = a.omega_max;
  if (a.refine) {
    static const double kOffsets[] = {0.0, -0.25, 0.25, -0.5, 0.5, -1.0, 1.0, -2.0, 2.0, -4.0, 4.0};
    for (const ComplexFrequency& f : modes) {
      const double width = std::max(std::abs(f.mu_bar), 1e-9 * f.nu_bar);
      for (const double t : kOffsets) {
        const double x = f.nu_bar + t * width;
        if (x > a.omega_min && x < a.omega_max) w.push_back(x);
      }
    }
  }
  sort_unique(w);
  return w;
}

std::vector<double> uniform_grid(const ResponseAnalysis& a) {
  ResponseAnalysis u = a;
  u.refine = false;
  return response_grid(u, {});
}

std::vector<double> local_maxima_grid(const std::vector<double>& uniform,
                                      const std::vector<std::size_t>& peaks) {
  std::vector<double> w = uniform;
  for (const std::size_t i : peaks)
    for (const double t : {0.25, 0.5, 0.75}) {
      if (i > 0) w.push_back(uniform[i - 1] + t * (uniform[i] - uniform[i - 1]));
      if (i + 1 < uniform.size()) w.push_back(uniform[i] + t * (uniform[i + 1] - uniform[i]));
    }
  sort_unique(w);
  return w;
}

void Curve::add(const Eigen::MatrixXcd& X, int col) {
  Eigen::Index s = 0;
  amplitude.push_back(X.col(col).cwiseAbs().maxCoeff(&s));
  blade.push_back(static_cast<int>(s));
}

std::vector<std::size_t> local_maxima(const Curve& a, const Curve& b) {
  std::vector<std::size_t> out;
  for (const Curve* c : {&a, &b}) {
    const std::vector<double>& v = c->amplitude;
    for (std::size_t i = 0; i < v.size(); ++i)
      if ((i == 0 || v[i] >= v[i - 1]) && (i + 1 == v.size() || v[i] >= v[i + 1]) && v[i] > 0.0)
        out.push_back(i);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void sweep_and_write(CsvWriter& csv, int R, double k, const std::vector<double>& grid,
                     const ResponseSweepFn& solve, std::size_t chunk, Progress& progress,
                     double units_per_point, Curve& h, Curve& alpha) {
  h = Curve();
  alpha = Curve();
  for (std::size_t first = 0; first < grid.size(); first += chunk) {
    const std::vector<double> part(
        grid.begin() + static_cast<std::ptrdiff_t>(first),
        grid.begin() + static_cast<std::ptrdiff_t>(std::min(grid.size(), first + chunk)));
    const std::vector<ForcedResponse> res = solve(part);
    for (std::size_t i = 0; i < part.size(); ++i) {
      write_rows(csv, R, k, part[i], res[i].blades);
      h.add(res[i].blades, 0);
      alpha.add(res[i].blades, 1);
    }
    progress.advance(units_per_point * static_cast<double>(part.size()));
  }
}

ResponsePeak refine_peak(const ResponseFn& response, const std::vector<double>& grid,
                         const Curve& curve, ResponseDof dof, double tolerance) {
  const auto best = static_cast<std::size_t>(
      std::max_element(curve.amplitude.begin(), curve.amplitude.end()) - curve.amplitude.begin());
  const double lo = grid[best == 0 ? 0 : best - 1];
  const double hi = grid[std::min(best + 1, grid.size() - 1)];
  ResponsePeak grid_peak;
  grid_peak.omega_ratio = grid[best];
  grid_peak.amplitude = curve.amplitude[best];
  grid_peak.blade = curve.blade[best];
  if (!(hi > lo)) return grid_peak;
  PeakSearchOptions o;
  o.dof = dof;
  o.grid_points = 9;
  o.refined_candidates = 3;
  o.tolerance = tolerance * hi;
  const ResponsePeak p = find_response_peak(response, lo, hi, o);
  return p.amplitude >= grid_peak.amplitude ? p : grid_peak;
}

}  // namespace bladerow::cli
