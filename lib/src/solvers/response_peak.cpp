#include "bladerow/solvers/response_peak.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bladerow/solvers/forced_response.hpp"
#include "structure/validation.hpp"

namespace bladerow {

void PeakSearchOptions::validate() const {
  if (grid_points < 3) {
    throw std::invalid_argument("PeakSearchOptions: grid_points must be >= 3 (got " +
                                std::to_string(grid_points) + ")");
  }
  if (refined_candidates < 1) {
    throw std::invalid_argument("PeakSearchOptions: refined_candidates must be >= 1 (got " +
                                std::to_string(refined_candidates) + ")");
  }
  detail::require_positive("PeakSearchOptions: ", "tolerance", tolerance);
}

namespace {
struct Sample {
  double amplitude;
  int blade;
};

Sample evaluate(const std::function<Eigen::MatrixXcd(double)>& response, double w, int column) {
  const Eigen::MatrixXcd x = response(w);
  Eigen::Index blade = 0;
  const double amplitude = x.col(column).cwiseAbs().maxCoeff(&blade);
  return {amplitude, static_cast<int>(blade)};
}
}  // namespace

ResponsePeak find_response_peak(const std::function<Eigen::MatrixXcd(double)>& response, double lo,
                                double hi, const PeakSearchOptions& options) {
  options.validate();
  detail::require_positive("find_response_peak: ", "lo", lo);
  if (!std::isfinite(hi) || !(hi > lo)) {
    detail::throw_invalid("find_response_peak: ", "hi must be finite and > lo", hi);
  }
  const int column = options.dof == ResponseDof::Bending ? 0 : 1;
  const int n = options.grid_points;
  std::vector<double> w(static_cast<std::size_t>(n));
  std::vector<Sample> f(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    w[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
    f[i] = evaluate(response, w[i], column);
  }
  // Local maxima of the grid (ends included), largest first.
  std::vector<int> maxima;
  for (int i = 0; i < n; ++i) {
    const bool left = i == 0 || f[i].amplitude >= f[i - 1].amplitude;
    const bool right = i == n - 1 || f[i].amplitude >= f[i + 1].amplitude;
    if (left && right) maxima.push_back(i);
  }
  std::sort(maxima.begin(), maxima.end(),
            [&](int a, int b) { return f[a].amplitude > f[b].amplitude; });
  if (static_cast<int>(maxima.size()) > options.refined_candidates) {
    maxima.resize(static_cast<std::size_t>(options.refined_candidates));
  }

  ResponsePeak best{w[maxima.front()], f[maxima.front()].amplitude, f[maxima.front()].blade};
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i : maxima) {
    // Golden-section search for the maximum on the bracket [w_{i-1}, w_{i+1}] (clipped).
    double a = w[std::max(i - 1, 0)];
    double b = w[std::min(i + 1, n - 1)];
    double c = b - golden * (b - a);
    double d = a + golden * (b - a);
    Sample fc = evaluate(response, c, column);
    Sample fd = evaluate(response, d, column);
    // (At most 200 steps: the bracket shrinks by 0.618 per step, below any double spacing.)
    for (int step = 0; step < 200 && b - a > options.tolerance; ++step) {
      if (fc.amplitude >= fd.amplitude) {
        b = d;
        d = c;
        fd = fc;
        c = b - golden * (b - a);
        fc = evaluate(response, c, column);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + golden * (b - a);
        fd = evaluate(response, d, column);
      }
    }
    const std::pair<double, Sample> top =
        fc.amplitude >= fd.amplitude ? std::make_pair(c, fc) : std::make_pair(d, fd);
    if (top.second.amplitude > best.amplitude) {
      best = ResponsePeak{top.first, top.second.amplitude, top.second.blade};
    }
  }
  return best;
}

ResponsePeak find_response_peak(const AeroelasticSystem& system, const WakeExcitation& excitation,
                                double lo, double hi, const PeakSearchOptions& options) {
  return find_response_peak([&](double w) { return solve_response(system, excitation, w).blades; },
                            lo, hi, options);
}

}  // namespace bladerow
