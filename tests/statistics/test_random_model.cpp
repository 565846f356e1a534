// The random model (statistics/random_model.hpp): each distribution's sample mean and variance
// within 3 standard errors of the model, the correlation, how deviations are applied, sample
// independence of order, and the validation messages.
#include <gtest/gtest.h>

#include <cmath>

#include "bladerow/statistics/random_model.hpp"
#include "study_rows.hpp"

namespace bladerow {
namespace {

using stats_test::omega_alpha_model;
using stats_test::rotor12_blade;

constexpr int kBlades = 50;
constexpr int kSamples = 400;  // 20000 deviates per property

struct Moments {
  double mean = 0.0, variance = 0.0, fourth = 0.0;
  int n = 0;
};

Moments moments(const RandomModel& m, int column, double sigma) {
  std::vector<double> v;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::MatrixXd d = sample_deviations(m, kBlades, sigma, sample_seed(99, i));
    for (int s = 0; s < kBlades; ++s) v.push_back(d(s, column));
  }
  Moments r;
  r.n = static_cast<int>(v.size());
  for (double x : v) r.mean += x / r.n;
  for (double x : v) {
    r.variance += (x - r.mean) * (x - r.mean) / (r.n - 1);
    r.fourth += std::pow(x - r.mean, 4) / r.n;
  }
  return r;
}

/// Mean and variance of one distribution at sigma within 3 standard errors of the model
/// (the variance's SE from the sample's fourth moment: sqrt((m4 - s^4) / n)).
void expect_model_moments(Distribution d, double truncation) {
  RandomModel m = omega_alpha_model(d);
  m.properties[0].truncation = truncation;
  const double sigma = 0.02;
  const Moments r = moments(m, 0, sigma);
  const double variance = sigma * sigma * unit_variance(m.properties[0]);
  EXPECT_NEAR(r.mean, 0.0, 3.0 * std::sqrt(variance / r.n)) << ToString(d);
  const double se_var = std::sqrt((r.fourth - r.variance * r.variance) / r.n);
  EXPECT_NEAR(r.variance, variance, 3.0 * se_var) << ToString(d) << " c = " << truncation;
}

TEST(RandomModel, MeansAndVariancesWithinThreeStandardErrors) {
  expect_model_moments(Distribution::Normal, 3.0);
  expect_model_moments(Distribution::Uniform, 3.0);
  expect_model_moments(Distribution::TruncatedNormal, 2.0);  // normal proposals
  expect_model_moments(Distribution::TruncatedNormal, 0.5);  // uniform proposals
}

TEST(RandomModel, BoundsOfUniformAndTruncatedNormal) {
  for (const auto& [d, bound] : {std::pair{Distribution::Uniform, std::sqrt(3.0)},
                                 std::pair{Distribution::TruncatedNormal, 1.5}}) {
    RandomModel m = omega_alpha_model(d);
    m.properties[0].truncation = 1.5;
    for (int i = 0; i < 50; ++i) {
      const Eigen::MatrixXd w = unit_deviates(m, kBlades, sample_seed(5, i));
      EXPECT_LE(w.cwiseAbs().maxCoeff(), bound) << ToString(d);
    }
  }
}

TEST(RandomModel, CorrelationWithinThreeStandardErrors) {
  RandomModel m = omega_alpha_model();
  PropertyModel h;
  h.field = BladeField::OmegaH;
  h.sigma_ratio = 2.0;
  m.properties.push_back(h);
  const double rho = 0.6;
  m.correlation = (Eigen::MatrixXd(2, 2) << 1.0, rho, rho, 1.0).finished();
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  int n = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::MatrixXd d = sample_deviations(m, kBlades, 0.01, sample_seed(3, i));
    for (int s = 0; s < kBlades; ++s, ++n) {
      sxy += d(s, 0) * d(s, 1);
      sxx += d(s, 0) * d(s, 0);
      syy += d(s, 1) * d(s, 1);
    }
  }
  EXPECT_NEAR(sxy / std::sqrt(sxx * syy), rho, 3.0 * (1.0 - rho * rho) / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(syy / sxx), 2.0, 0.05);  // sigma_ratio
}

TEST(RandomModel, AppliedRelativeAndAbsoluteToTheTunedBlade) {
  RandomModel m = omega_alpha_model();
  PropertyModel x;
  x.field = BladeField::XAlpha;
  x.scale = MistuningScale::Absolute;
  x.sigma_ratio = 0.5;
  m.properties.push_back(x);
  const BladeRow tuned = make_tuned_row(8, rotor12_blade(), DofModel::Coupled);
  const std::uint64_t seed = sample_seed(1, 2);
  const BladeRow row = sample_row(tuned, m, 0.01, seed);
  const Eigen::MatrixXd d = sample_deviations(m, 8, 0.01, seed);
  for (int s = 0; s < 8; ++s) {
    EXPECT_EQ(row.blades[s].omega_alpha, 1.0 * (1.0 + d(s, 0)));
    EXPECT_EQ(row.blades[s].x_alpha, 0.0 + d(s, 1));
    EXPECT_EQ(row.blades[s].mu, tuned.blades[s].mu);
  }
  // sigma = 0 gives the tuned row exactly.
  const BladeRow zero = sample_row(tuned, m, 0.0, seed);
  for (int s = 0; s < 8; ++s) EXPECT_TRUE(zero.blades[s] == tuned.blades[s]);
}

TEST(RandomModel, ASampleDependsOnItsSeedOnly) {
  const RandomModel m = omega_alpha_model();
  const Eigen::MatrixXd late = unit_deviates(m, kBlades, sample_seed(42, 17));
  for (int i = 0; i < 17; ++i) unit_deviates(m, kBlades, sample_seed(42, i));
  EXPECT_EQ(unit_deviates(m, kBlades, sample_seed(42, 17)), late);
  EXPECT_NE(unit_deviates(m, kBlades, sample_seed(42, 18)), late);
  EXPECT_NE(unit_deviates(m, kBlades, sample_seed(43, 17)), late);
}

TEST(RandomModel, RejectsInvalidModels) {
  const auto message = [](const RandomModel& m) {
    try {
      m.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  RandomModel m;
  EXPECT_NE(message(m).find("at least one"), std::string::npos);
  m = omega_alpha_model();
  m.properties.push_back(m.properties[0]);
  EXPECT_NE(message(m).find("already"), std::string::npos);
  m = omega_alpha_model(Distribution::Uniform);
  PropertyModel h;
  h.field = BladeField::OmegaH;
  m.properties.push_back(h);
  m.correlation = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_NE(message(m).find("must be normal"), std::string::npos);
  m.properties[0].distribution = Distribution::Normal;
  m.correlation = (Eigen::MatrixXd(2, 2) << 1.0, 1.2, 1.2, 1.0).finished();
  EXPECT_NE(message(m).find("correlation(0, 1)"), std::string::npos);
  m.correlation = (Eigen::MatrixXd(2, 2) << 1.0, 1.0, 1.0, 1.0).finished();
  EXPECT_NE(message(m).find("positive definite"), std::string::npos);
  m.correlation = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_NE(message(m).find("2 x 2"), std::string::npos);
  m = omega_alpha_model();
  m.properties[0].sigma_ratio = -1.0;
  EXPECT_NE(message(m).find("sigma_ratio"), std::string::npos);
  // A sampled blade outside its range is an error naming the level.
  RandomModel wide = omega_alpha_model();
  const BladeRow tuned = make_tuned_row(8, rotor12_blade(), DofModel::Coupled);
  EXPECT_THROW(sample_row(tuned, wide, 10.0, sample_seed(0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
