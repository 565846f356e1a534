#pragma once
// One per-sample result of a Monte Carlo study: a row of issue 14's samples.csv (long form)
//   level,sample,seed,quantity,R,k,value,blade,omega_ratio
// field for field ("nan" in the CSV where a field does not apply: R = -1, blade = -1,
// omega_ratio / k NaN here), plus the computation's status.
//
// Quantities (quantity, then the fields that apply):
//   amplification  R, k (the response's), value = the largest blade's peak amplitude over the
//                  band / the tuned row's peak in the same band (band_peak.hpp), blade and
//                  omega_ratio of the sample's peak;
//   mu_bar         k, value = mu_bar of the least stable mode (> 0 unstable);
//   localisation   k, value = 1/IPR of that mode (least_stable_mode.hpp), an addition to the
//                  issue's list of quantities (same k as mu_bar);
//   flutter_speed  k = k_F, value = V_F / (b omega0) of the critical crossing; +inf when the
//                  row is stable over the whole k range (right-censored: V_F above the range's
//                  speeds), 0 when it is already unstable at k_max (left-censored: below).
// A sample whose computation failed has value NaN and a status other than Converged /
// Uncertified (summary.hpp), with the layer's message.
#include <cstdint>
#include <string>

#include "bladerow/structure/blade_properties.hpp"
#include "bladerow/summary.hpp"

namespace bladerow {

enum class Quantity { Amplification, MuBar, Localisation, FlutterSpeed };
/// "amplification", "mu_bar", "localisation", "flutter_speed" (samples.csv's names).
std::string ToString(Quantity quantity);
Quantity QuantityFromString(const std::string& name);

struct SampleRecord {
  double level = 0.0;      ///< sigma of the study level
  int sample = 0;          ///< i = 0 .. samples - 1
  std::uint64_t seed = 0;  ///< sample_seed(study seed, i) (counter_random.hpp)
  Quantity quantity = Quantity::Amplification;
  int R = -1;                ///< engine order; -1 (nan) where it does not apply
  double k = 0.0;            ///< reduced frequency; NaN where it does not apply
  double value = 0.0;        ///< see above; NaN for a failed sample
  int blade = -1;            ///< -1 (nan) where it does not apply
  double omega_ratio = 0.0;  ///< NaN where it does not apply
  Status status = Status::Converged;
  std::string message;  ///< empty when converged
};

/// The exact blades a sample used (issue 14's sample_blades.csv, keep_blades = true):
/// level,sample,blade,mu,r_alpha,x_alpha,a,omega_h,omega_alpha,zeta_h,zeta_alpha.
struct SampleBlade {
  double level = 0.0;
  int sample = 0;
  int blade = 0;
  BladeProperties properties;
};

}  // namespace bladerow
