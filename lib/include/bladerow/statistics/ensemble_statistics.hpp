#pragma once
// Statistics of a Monte Carlo study's records (sample_record.hpp), per level and quantity
// (issue 14's statistics.csv): count, mean, standard deviation, min, max, and percentiles with
// distribution-free confidence intervals from order statistics.
//
// Percentile point estimate (Hyndman & Fan 1996, type 7, numpy's default): with the n values
// sorted, x_(1) <= ... <= x_(n), and h = (n - 1) p, x_p = x_(1+floor h) + (h - floor h)
// (x_(2+floor h) - x_(1+floor h)).
// Confidence interval (order statistics, exact for any continuous distribution): with
// B(j) = P(Binomial(n, p) <= j), the event x_(l) <= xi_p < x_(u) has probability
// B(u - 1) - B(l - 1). The interval is [x_(l), x_(u)] with l the largest rank such that
// B(l - 1) <= (1 - confidence)/2 and u the smallest with B(u - 1) >= (1 + confidence)/2, so
// each tail holds at most (1 - confidence)/2 and the coverage B(u - 1) - B(l - 1) (reported)
// is at least `confidence`. When no such l (u) exists, e.g. p = 0.99 with n < 300 at 95 %,
// that side is unbounded: rank 0 and -inf (rank n + 1 and +inf). Not a bootstrap.
// Non-finite values: a failed sample (NaN) is counted in `failed` and left out; infinite
// values (a censored flutter speed, sample_record.hpp) are kept in the order statistics and
// left out of the mean, standard deviation, min and max (`finite` counts the rest).
#include <vector>

#include "bladerow/statistics/sample_record.hpp"

namespace bladerow {

struct PercentileEstimate {
  double probability = 0.5;  ///< p in (0, 1)
  double value = 0.0;        ///< type 7 estimate of the p-quantile
  double lower = 0.0;        ///< x_(lower_rank) or -inf
  double upper = 0.0;        ///< x_(upper_rank) or +inf
  int lower_rank = 0;        ///< 1-based; 0 when unbounded below
  int upper_rank = 0;        ///< 1-based; n + 1 when unbounded above
  double coverage = 0.0;     ///< B(upper_rank - 1) - B(lower_rank - 1), >= confidence
};

/// The estimate from `values` (NaN-free, n >= 1, any order), p in (0, 1), confidence in
/// (0, 1). Throws std::invalid_argument naming the argument.
PercentileEstimate percentile_estimate(std::vector<double> values, double probability,
                                       double confidence = 0.95);

struct QuantityStatistics {
  double level = 0.0;
  Quantity quantity = Quantity::Amplification;
  int R = -1;       ///< engine order (amplification), else -1
  double k = 0.0;   ///< the quantity's fixed k; NaN for flutter_speed (k_F varies)
  int samples = 0;  ///< records
  int failed = 0;   ///< NaN values
  int finite = 0;   ///< finite values (the moments are over these)
  double mean = 0.0, std_dev = 0.0, min = 0.0, max = 0.0;  ///< std_dev with n - 1
  std::vector<PercentileEstimate> percentiles;             ///< one per requested probability
};

/// One entry per (level, quantity, R) in the records' first-appearance order; percentiles at
/// `probabilities` (default 5, 50, 95, 99 %). An entry with no usable value has NaN moments
/// and no percentiles.
std::vector<QuantityStatistics> summarize(const std::vector<SampleRecord>& records,
                                          double confidence = 0.95,
                                          const std::vector<double>& probabilities = {0.05, 0.5,
                                                                                      0.95, 0.99});

}  // namespace bladerow
