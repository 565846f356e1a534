#include "bladerow/statistics/ensemble_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "structure/validation.hpp"

namespace bladerow {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// B(j) for j = 0 .. n: the binomial CDF, by the pmf's recurrence in logarithms
/// (ln f(j + 1) = ln f(j) + ln((n - j) / (j + 1)) + ln(p / (1 - p)), ln f(0) = n ln(1 - p)).
std::vector<double> binomial_cdf(int n, double p) {
  std::vector<double> cdf(static_cast<std::size_t>(n) + 1);
  double log_f = n * std::log1p(-p);
  const double log_odds = std::log(p) - std::log1p(-p);
  double sum = 0.0;
  for (int j = 0; j <= n; ++j) {
    sum += std::exp(log_f);
    cdf[static_cast<std::size_t>(j)] = std::min(sum, 1.0);
    log_f += std::log(static_cast<double>(n - j) / static_cast<double>(j + 1)) + log_odds;
  }
  cdf.back() = 1.0;
  return cdf;
}

double type7(const std::vector<double>& x, double p) {
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const double frac = h - std::floor(h);
  if (lo + 1 >= x.size() || frac == 0.0 || x[lo] == x[lo + 1]) return x[lo];
  return x[lo] + frac * (x[lo + 1] - x[lo]);
}

}  // namespace

PercentileEstimate percentile_estimate(std::vector<double> values, double probability,
                                       double confidence) {
  if (values.empty()) throw std::invalid_argument("percentile_estimate: no values");
  if (!(probability > 0.0 && probability < 1.0)) {
    detail::throw_invalid("percentile_estimate: ", "probability must be in (0, 1)", probability);
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    detail::throw_invalid("percentile_estimate: ", "confidence must be in (0, 1)", confidence);
  }
  for (const double v : values) {
    if (std::isnan(v)) throw std::invalid_argument("percentile_estimate: a value is NaN");
  }
  std::sort(values.begin(), values.end());
  const int n = static_cast<int>(values.size());
  const std::vector<double> b = binomial_cdf(n, probability);
  const auto cdf = [&](int j) { return j < 0 ? 0.0 : b[static_cast<std::size_t>(j)]; };
  const double tail = 0.5 * (1.0 - confidence);
  PercentileEstimate e;
  e.probability = probability;
  e.value = type7(values, probability);
  e.lower_rank = 0;
  for (int l = 1; l <= n && cdf(l - 1) <= tail; ++l) e.lower_rank = l;
  e.upper_rank = n + 1;
  for (int u = n; u >= 1 && cdf(u - 1) >= 1.0 - tail; --u) e.upper_rank = u;
  e.lower = e.lower_rank == 0 ? -kInf : values[static_cast<std::size_t>(e.lower_rank - 1)];
  e.upper = e.upper_rank == n + 1 ? kInf : values[static_cast<std::size_t>(e.upper_rank - 1)];
  e.coverage = (e.upper_rank == n + 1 ? 1.0 : cdf(e.upper_rank - 1)) - cdf(e.lower_rank - 1);
  return e;
}

std::vector<QuantityStatistics> summarize(const std::vector<SampleRecord>& records,
                                          double confidence,
                                          const std::vector<double>& probabilities) {
  std::vector<QuantityStatistics> out;
  std::vector<std::vector<double>> values;
  for (const SampleRecord& r : records) {
    std::size_t g = 0;
    while (g < out.size() &&
           !(out[g].level == r.level && out[g].quantity == r.quantity && out[g].R == r.R)) {
      ++g;
    }
    if (g == out.size()) {
      QuantityStatistics q;
      q.level = r.level;
      q.quantity = r.quantity;
      q.R = r.R;
      q.k = r.quantity == Quantity::FlutterSpeed ? kNaN : r.k;
      out.push_back(q);
      values.emplace_back();
    }
    ++out[g].samples;
    if (std::isnan(r.value)) {
      ++out[g].failed;
    } else {
      values[g].push_back(r.value);
    }
  }
  for (std::size_t g = 0; g < out.size(); ++g) {
    QuantityStatistics& q = out[g];
    double sum = 0.0;
    q.min = kInf;
    q.max = -kInf;
    for (const double v : values[g]) {
      if (!std::isfinite(v)) continue;
      ++q.finite;
      sum += v;
      q.min = std::min(q.min, v);
      q.max = std::max(q.max, v);
    }
    if (q.finite == 0) {
      q.mean = q.std_dev = q.min = q.max = kNaN;
    } else {
      q.mean = sum / q.finite;
      double ss = 0.0;
      for (const double v : values[g]) {
        if (std::isfinite(v)) ss += (v - q.mean) * (v - q.mean);
      }
      q.std_dev = q.finite > 1 ? std::sqrt(ss / (q.finite - 1)) : kNaN;
    }
    if (!values[g].empty()) {
      for (const double p : probabilities) {
        q.percentiles.push_back(percentile_estimate(values[g], p, confidence));
      }
    }
  }
  return out;
}

}  // namespace bladerow
