// Percentiles and their order-statistic confidence intervals (statistics/ensemble_statistics.hpp):
// the type-7 estimate, the ranks against a direct binomial sum, and a simulation with a known
// distribution (uniform: the p-quantile is p) whose empirical coverage must match the stated
// coverage within 3 binomial standard errors; the moments of summarize().
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bladerow/statistics/counter_random.hpp"
#include "bladerow/statistics/ensemble_statistics.hpp"

namespace bladerow {
namespace {

double binomial_cdf_direct(int n, double p, int j) {
  double sum = 0.0;
  for (int i = 0; i <= j; ++i) {
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                    i * std::log(p) + (n - i) * std::log1p(-p));
  }
  return sum;
}

TEST(Percentiles, TypeSevenEstimate) {
  const std::vector<double> x = {5.0, 1.0, 4.0, 2.0, 3.0};  // sorted 1 .. 5
  EXPECT_DOUBLE_EQ(percentile_estimate(x, 0.5).value, 3.0);
  EXPECT_DOUBLE_EQ(percentile_estimate(x, 0.1).value, 1.4);  // h = 0.4
  EXPECT_DOUBLE_EQ(percentile_estimate(x, 0.95).value, 4.8);
  EXPECT_EQ(percentile_estimate({7.0}, 0.3).value, 7.0);
}

TEST(Percentiles, RanksFollowTheBinomialTails) {
  std::vector<double> x(200);
  for (int i = 0; i < 200; ++i) x[i] = i;
  for (const double p : {0.05, 0.5, 0.95}) {
    const PercentileEstimate e = percentile_estimate(x, p, 0.9);
    const int n = 200;
    ASSERT_GE(e.lower_rank, 1);
    ASSERT_LE(e.upper_rank, n);
    // Each tail at most 5 %, and neither rank can move inwards.
    EXPECT_LE(binomial_cdf_direct(n, p, e.lower_rank - 1), 0.05 + 1e-12);
    EXPECT_GT(binomial_cdf_direct(n, p, e.lower_rank), 0.05 - 1e-12);
    EXPECT_GE(binomial_cdf_direct(n, p, e.upper_rank - 1), 0.95 - 1e-12);
    EXPECT_LT(binomial_cdf_direct(n, p, e.upper_rank - 2), 0.95 + 1e-12);
    EXPECT_NEAR(
        e.coverage,
        binomial_cdf_direct(n, p, e.upper_rank - 1) - binomial_cdf_direct(n, p, e.lower_rank - 1),
        1e-10);
    EXPECT_GE(e.coverage, 0.9);
    EXPECT_EQ(e.lower, e.lower_rank - 1.0);
    EXPECT_EQ(e.upper, e.upper_rank - 1.0);
  }
  // p = 0.99 from 100 values at 95 %: no upper order statistic is high enough.
  std::vector<double> small(x.begin(), x.begin() + 100);
  const PercentileEstimate top = percentile_estimate(small, 0.99, 0.95);
  EXPECT_EQ(top.upper_rank, 101);
  EXPECT_EQ(top.upper, std::numeric_limits<double>::infinity());
}

TEST(Percentiles, IntervalsCoverTheTrueQuantileAtTheStatedRate) {
  constexpr int kTrials = 1000, kN = 150;
  for (const double p : {0.05, 0.5, 0.95}) {
    int covered = 0;
    double coverage = 0.0;
    for (int t = 0; t < kTrials; ++t) {
      std::vector<double> x(kN);
      for (int i = 0; i < kN; ++i) {
        x[i] = counter_uniform({sample_seed(314, t), static_cast<std::uint64_t>(i), 0, 0});
      }
      const PercentileEstimate e = percentile_estimate(x, p, 0.95);
      coverage = e.coverage;  // the same ranks for every trial (they depend on n and p only)
      covered += (e.lower <= p && p < e.upper) ? 1 : 0;
    }
    const double rate = static_cast<double>(covered) / kTrials;
    const double se = std::sqrt(coverage * (1.0 - coverage) / kTrials);
    EXPECT_NEAR(rate, coverage, 3.0 * se) << "p = " << p;
    EXPECT_GE(coverage, 0.95);
    std::printf("[ percentiles ] p = %.2f: covered %.3f, stated %.4f (n = %d, %d trials)\n", p,
                rate, coverage, kN, kTrials);
  }
}

TEST(Percentiles, SummarizeGroupsAndMoments) {
  std::vector<SampleRecord> records;
  for (int i = 0; i < 10; ++i) {
    SampleRecord r;
    r.level = 0.01;
    r.sample = i;
    r.quantity = Quantity::FlutterSpeed;
    r.value = i < 8 ? 1.0 + i
                    : (i == 8 ? std::numeric_limits<double>::infinity()
                              : std::numeric_limits<double>::quiet_NaN());
    records.push_back(r);
    r.quantity = Quantity::Amplification;
    r.R = 3;
    r.k = 1.2;
    r.value = 2.0;
    records.push_back(r);
  }
  const std::vector<QuantityStatistics> s = summarize(records);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].quantity, Quantity::FlutterSpeed);
  EXPECT_EQ(s[0].samples, 10);
  EXPECT_EQ(s[0].failed, 1);
  EXPECT_EQ(s[0].finite, 8);
  EXPECT_DOUBLE_EQ(s[0].mean, 4.5);
  EXPECT_DOUBLE_EQ(s[0].std_dev, std::sqrt(6.0));
  EXPECT_EQ(s[0].min, 1.0);
  EXPECT_EQ(s[0].max, 8.0);
  EXPECT_TRUE(std::isnan(s[0].k));
  ASSERT_EQ(s[0].percentiles.size(), 4u);
  EXPECT_EQ(s[0].percentiles[3].value, std::numeric_limits<double>::infinity());  // censored
  EXPECT_EQ(s[1].R, 3);
  EXPECT_EQ(s[1].k, 1.2);
  EXPECT_EQ(s[1].std_dev, 0.0);
  EXPECT_EQ(s[1].percentiles[1].value, 2.0);
}

}  // namespace
}  // namespace bladerow
