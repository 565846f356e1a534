#include "bladerow/statistics/random_model.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "bladerow/statistics/counter_random.hpp"
#include "structure/validation.hpp"

namespace bladerow {

namespace {

constexpr int kMaxRejections = 1000;  // acceptance >= 0.6: never reached in practice

std::string property_name(std::size_t p) {
  return "RandomModel: properties[" + std::to_string(p) + "] ";
}

double truncated_normal(const PropertyModel& m, CounterKey key) {
  const double c = m.truncation;
  for (int attempt = 0; attempt < kMaxRejections; ++attempt) {
    key.draw = static_cast<std::uint64_t>(attempt);
    if (c >= 1.0) {
      const double z = counter_normal(key);
      if (std::abs(z) <= c) return z;
    } else {
      CounterKey a = key, b = key;
      a.draw = 2 * key.draw;
      b.draw = 2 * key.draw + 1;
      const double x = c * (2.0 * counter_uniform(a) - 1.0);
      if (counter_uniform(b) <= std::exp(-0.5 * x * x)) return x;
    }
  }
  throw std::runtime_error("truncated normal: no proposal accepted in 1000 attempts");
}

double unit_deviate(const PropertyModel& m, const CounterKey& key) {
  switch (m.distribution) {
    case Distribution::Normal:
      return counter_normal(key);
    case Distribution::Uniform:
      return std::sqrt(3.0) * (2.0 * counter_uniform(key) - 1.0);
    case Distribution::TruncatedNormal:
      return truncated_normal(m, key);
  }
  throw std::invalid_argument("Distribution: unknown enumerator");
}

}  // namespace

std::string ToString(Distribution distribution) {
  switch (distribution) {
    case Distribution::Normal:
      return "normal";
    case Distribution::Uniform:
      return "uniform";
    case Distribution::TruncatedNormal:
      return "truncated-normal";
  }
  throw std::invalid_argument("Distribution: unknown enumerator");
}

Distribution DistributionFromString(const std::string& name) {
  for (Distribution d :
       {Distribution::Normal, Distribution::Uniform, Distribution::TruncatedNormal}) {
    if (name == ToString(d)) return d;
  }
  throw std::invalid_argument(
      "distribution must be one of normal, uniform, truncated-normal (got '" + name + "')");
}

void RandomModel::validate() const {
  if (properties.empty()) {
    throw std::invalid_argument("RandomModel: properties must hold at least one property");
  }
  for (std::size_t p = 0; p < properties.size(); ++p) {
    const PropertyModel& m = properties[p];
    detail::require_non_negative(property_name(p), "sigma_ratio", m.sigma_ratio);
    detail::require_positive(property_name(p), "truncation", m.truncation);
    for (std::size_t q = 0; q < p; ++q) {
      if (properties[q].field == m.field) {
        throw std::invalid_argument(property_name(p) + "field " + ToString(m.field) +
                                    " is already properties[" + std::to_string(q) + "]");
      }
    }
  }
  if (correlation.size() == 0) return;
  const auto n = static_cast<Eigen::Index>(properties.size());
  if (correlation.rows() != n || correlation.cols() != n) {
    throw std::invalid_argument("RandomModel: correlation must be " + std::to_string(n) + " x " +
                                std::to_string(n) + " (one row per property), got " +
                                std::to_string(correlation.rows()) + " x " +
                                std::to_string(correlation.cols()));
  }
  for (std::size_t p = 0; p < properties.size(); ++p) {
    if (properties[p].distribution != Distribution::Normal) {
      throw std::invalid_argument(property_name(p) + "correlated properties must be normal (got " +
                                  ToString(properties[p].distribution) + ")");
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (correlation(i, i) != 1.0) {
      detail::throw_invalid("RandomModel: ", "correlation diagonal entries must be 1",
                            correlation(i, i));
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      const double c = correlation(i, j);
      if (!std::isfinite(c) || c != correlation(j, i) || std::abs(c) > 1.0) {
        detail::throw_invalid(
            "RandomModel: correlation(" + std::to_string(i) + ", " + std::to_string(j) + ") ",
            "must be finite, in [-1, 1] and symmetric", c);
      }
    }
  }
  if (Eigen::LLT<Eigen::MatrixXd>(correlation).info() != Eigen::Success) {
    throw std::invalid_argument("RandomModel: correlation must be positive definite");
  }
}

Eigen::MatrixXd unit_deviates(const RandomModel& model, int blades, std::uint64_t seed) {
  model.validate();
  if (blades < 1) {
    throw std::invalid_argument("unit_deviates: blades must be >= 1 (got " +
                                std::to_string(blades) + ")");
  }
  const auto n = static_cast<Eigen::Index>(model.properties.size());
  Eigen::MatrixXd w(blades, n);
  for (int s = 0; s < blades; ++s) {
    for (Eigen::Index p = 0; p < n; ++p) {
      const CounterKey key{seed, static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(p), 0};
      w(s, p) = unit_deviate(model.properties[static_cast<std::size_t>(p)], key);
    }
  }
  if (model.correlation.size() > 0) {
    const Eigen::MatrixXd l = Eigen::LLT<Eigen::MatrixXd>(model.correlation).matrixL();
    w = (w * l.transpose()).eval();  // row s: (L z_s)^T
  }
  return w;
}

Eigen::MatrixXd sample_deviations(const RandomModel& model, int blades, double sigma,
                                  std::uint64_t seed) {
  detail::require_non_negative("sample_deviations: ", "sigma", sigma);
  Eigen::MatrixXd d = unit_deviates(model, blades, seed);
  for (Eigen::Index p = 0; p < d.cols(); ++p) {
    d.col(p) *= sigma * model.properties[static_cast<std::size_t>(p)].sigma_ratio;
  }
  return d;
}

BladeRow sample_row(const BladeRow& tuned, const RandomModel& model, double sigma,
                    std::uint64_t seed) {
  tuned.validate();
  if (!is_tuned(tuned)) {
    throw std::invalid_argument("sample_row: the base row must be tuned (every blade equal)");
  }
  const Eigen::MatrixXd d = sample_deviations(model, tuned.size(), sigma, seed);
  BladeRow row = tuned;
  for (int s = 0; s < row.size(); ++s) {
    for (Eigen::Index p = 0; p < d.cols(); ++p) {
      const PropertyModel& m = model.properties[static_cast<std::size_t>(p)];
      const double f0 = get_field(tuned.blades[static_cast<std::size_t>(s)], m.field);
      const double v = m.scale == MistuningScale::Relative ? f0 * (1.0 + d(s, p)) : f0 + d(s, p);
      set_field(row.blades[static_cast<std::size_t>(s)], m.field, v);
    }
  }
  try {
    row.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("sample_row (sigma = ") + detail::format_value(sigma) +
                                "): " + e.what());
  }
  return row;
}

double unit_variance(const PropertyModel& property) {
  if (property.distribution != Distribution::TruncatedNormal) return 1.0;
  const double c = property.truncation;
  const double pdf = std::exp(-0.5 * c * c) / std::sqrt(2.0 * 3.14159265358979323846);
  const double mass = std::erf(c / std::sqrt(2.0));  // 2 Phi(c) - 1
  return 1.0 - 2.0 * c * pdf / mass;
}

}  // namespace bladerow
