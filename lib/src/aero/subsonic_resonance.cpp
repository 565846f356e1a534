// Acoustic resonances of the subsonic cascade (subsonic_cascade.hpp, docs/compressible.md §3).
//
// Mode m of the row varies like e^{i sigma eta} along the cascade line, sigma = (beta + 2 pi m)
// / s. With the flow along the chord, the convected wave equation gives its wavenumber gamma
// normal to the cascade line from (Omega = k + sigma sin xi, A = 1 - M^2 cos^2 xi)
//   A gamma^2 - 2 M^2 Omega cos(xi) gamma + sigma^2 - M^2 Omega^2 = 0,
// real roots (cut on) iff D = M^2 Omega^2 - A sigma^2 > 0, i.e. between the two roots of
// D = 0: sigma_pm = M k / (+-sqrt(A) - M sin xi) = (M k / B^2)(M sin xi +- sqrt(A)), using
// A - M^2 sin^2 xi = B^2. Hence beta_pm = s sigma_pm, and mode m is cut on iff
// beta_minus < beta + 2 pi m < beta_plus.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "bladerow/aero/subsonic_cascade.hpp"
#include "bladerow/aero/subsonic_source.hpp"

namespace bladerow {

AcousticResonances acoustic_resonances(const CascadeGeometry& geometry, double k, double mach) {
  if (!std::isfinite(mach) || mach < 0.0 || mach >= 1.0) {
    throw std::invalid_argument("acoustic_resonances: mach must be in [0, 1)");
  }
  if (!std::isfinite(k) || k <= 0.0) {
    throw std::invalid_argument("acoustic_resonances: k must be finite and > 0");
  }
  geometry.validate();
  AcousticResonances out;
  if (mach == 0.0) return out;
  const double s = 2.0 * geometry.gap_chord, xi = geometry.stagger;
  const double B2 = (1.0 - mach) * (1.0 + mach);
  const double root = std::sqrt((1.0 - mach * std::cos(xi)) * (1.0 + mach * std::cos(xi)));
  const double scale = s * mach * k / B2;
  out.beta_minus = scale * (mach * std::sin(xi) - root);
  out.beta_plus = scale * (mach * std::sin(xi) + root);
  for (double b : {out.beta_minus, out.beta_plus}) {
    double r = std::fmod(b, 2.0 * M_PI);
    if (r < 0.0) r += 2.0 * M_PI;
    out.betas.push_back(r);
  }
  std::sort(out.betas.begin(), out.betas.end());
  return out;
}

int AcousticResonances::cut_on_modes(double beta) const {
  if (betas.empty()) return 0;
  const double two_pi = 2.0 * M_PI;
  const long lo = static_cast<long>(std::ceil((beta_minus - beta) / two_pi));
  const long hi = static_cast<long>(std::floor((beta_plus - beta) / two_pi));
  long n = 0;
  for (long m = lo; m <= hi; ++m) {
    const double b = beta + two_pi * m;
    if (b > beta_minus && b < beta_plus) ++n;
  }
  return static_cast<int>(n);
}

double AcousticResonances::distance(double beta) const {
  double d = std::numeric_limits<double>::infinity();
  for (double b : betas) d = std::min(d, std::abs(std::remainder(beta - b, 2.0 * M_PI)));
  return d;
}

std::vector<double> row_resonant_frequencies(const CascadeGeometry& geometry, int blades,
                                             double mach, double k_min, double k_max) {
  std::vector<double> out;
  if (!(mach > 0.0)) return out;
  for (int r = 0; r < blades; ++r) {
    const double beta = 2.0 * M_PI * r / blades;
    for (const double k : resonant_frequencies(geometry, beta, mach, k_min, k_max))
      out.push_back(k);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace bladerow
