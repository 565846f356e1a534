#pragma once
// The random model of a mistuning study: which blade properties are random, how, and how the
// study's level sigma scales them; one sample row drawn from it (counter_random.hpp).
//
// For property p of blade s, at study level sigma (the `levels` of the study):
//   d_s,p = sigma_p w_s,p,   sigma_p = sigma * p.sigma_ratio,
// applied as structure/mistuning.hpp's apply_deviations does: Relative f_s = f0 (1 + d_s,p),
// Absolute f_s = f0 + d_s,p, f0 the tuned blade's value. The unit deviates w (independent of
// sigma: every level of a study uses the same w for sample i, common random numbers) are
//   Normal           w = z, z standard normal (counter_normal): mean 0, variance 1;
//   Uniform          w = sqrt(3) (2u - 1), u in (0, 1]: uniform on [-sqrt 3, sqrt 3], variance 1
//                    (so sigma is the standard deviation; the half-width is sqrt(3) sigma);
//   TruncatedNormal  w = z conditioned on |z| <= c (c = p.truncation > 0): mean 0, variance
//                    1 - 2 c phi(c) / (2 Phi(c) - 1) (< 1; phi, Phi the standard normal pdf and
//                    cdf). Drawn by rejection: for c >= 1 normal proposals (draw pairs 0, 1, ...),
//                    for c < 1 uniform proposals x = c (2 u_2j - 1) accepted when
//                    u_2j+1 <= exp(-x^2 / 2); acceptance >= 0.6 either way.
// Correlation: with a P x P correlation matrix C (symmetric, unit diagonal, positive definite;
// P = the number of properties) the blade's normal vector is L z, C = L L^T (Cholesky), z
// independent; blades stay independent. Correlation requires every property to be Normal
// (a copula for the others is not implemented: std::invalid_argument).
// Random numbers: property p of blade s uses CounterKey{sample_seed, s, p, draw}.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bladerow/statistics/counter_random.hpp"
#include "bladerow/structure/blade_field.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "bladerow/structure/mistuning.hpp"

namespace bladerow {

enum class Distribution {
  Normal,          ///< w standard normal
  Uniform,         ///< w uniform on [-sqrt 3, sqrt 3] (variance 1)
  TruncatedNormal  ///< w standard normal conditioned on |w| <= truncation (variance < 1)
};
/// "normal", "uniform", "truncated-normal".
std::string ToString(Distribution distribution);
Distribution DistributionFromString(const std::string& name);

struct PropertyModel {
  BladeField field = BladeField::OmegaAlpha;
  Distribution distribution = Distribution::Normal;
  MistuningScale scale = MistuningScale::Relative;
  double sigma_ratio = 1.0;  ///< sigma_p / sigma, finite, >= 0
  double truncation = 3.0;   ///< c of TruncatedNormal, in units of sigma_p, finite, > 0
};

struct RandomModel {
  std::vector<PropertyModel> properties;  ///< at least one; each field at most once
  Eigen::MatrixXd correlation;            ///< empty: independent; else P x P (see above)

  /// Throws std::invalid_argument naming the field (property index, correlation entry).
  void validate() const;
};

/// The unit deviates w (N x P, row s = blade s, column p = property p) of the sample with seed
/// `sample_seed` (counter_random.hpp's sample_seed(seed, i)). Validates the model.
Eigen::MatrixXd unit_deviates(const RandomModel& model, int blades, std::uint64_t sample_seed);

/// The deviations d = sigma_p w (N x P) at level sigma (finite, >= 0).
Eigen::MatrixXd sample_deviations(const RandomModel& model, int blades, double sigma,
                                  std::uint64_t sample_seed);

/// `tuned` (every blade the same) with the deviations applied (validated: a sampled blade
/// outside its admissible range, e.g. a relative frequency deviation <= -1, throws
/// std::invalid_argument naming the blade). omega0 is kept as `tuned` has it (unset: the
/// sample's mean omega_alpha, blade_row.hpp).
BladeRow sample_row(const BladeRow& tuned, const RandomModel& model, double sigma,
                    std::uint64_t sample_seed);

/// Variance of the unit deviate w of a property (1, 1, or the truncated formula above).
double unit_variance(const PropertyModel& property);

}  // namespace bladerow
