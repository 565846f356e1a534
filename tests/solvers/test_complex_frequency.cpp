// Eq. (12) and its root branch.
#include <gtest/gtest.h>

#include <cmath>

#include "bladerow/solvers/complex_frequency.hpp"
#include "test_models.hpp"

namespace bladerow {
namespace {

using test::cd;

TEST(ComplexFrequency, RecoversMuNuFromGamma) {
  // A motion e^{(mu + i nu) omega0 t} has omega/omega0 = nu - i mu, gamma = 1/(nu - i mu)^2.
  for (double mu : {-0.3, -1e-4, 0.0, 2e-3, 0.2}) {
    for (double nu : {0.1, 0.9, 1.0, 3.0}) {
      const cd gamma = 1.0 / ((nu - cd(0.0, 1.0) * mu) * (nu - cd(0.0, 1.0) * mu));
      const ComplexFrequency f = frequency_from_gamma(gamma);
      EXPECT_NEAR(f.mu_bar, mu, 1e-14);
      EXPECT_NEAR(f.nu_bar, nu, 1e-14);
    }
  }
}

TEST(ComplexFrequency, DampingSign) {
  // Im(gamma) < 0 <=> a decaying motion (positive damping), cf. a structural stiffness
  // K (1 + 2 i zeta): gamma = 1/(1 + 2 i zeta) for a single DOF at omega = omega0.
  const ComplexFrequency damped = frequency_from_gamma(1.0 / cd(1.0, 0.02));
  EXPECT_LT(damped.mu_bar, 0.0);
  // 1/sqrt(gamma) = sqrt(1 + 2 i zeta) ~ 1 + i zeta: the decay rate is ~zeta omega0.
  EXPECT_NEAR(damped.mu_bar, -0.01, 1e-5);
  EXPECT_GT(damped.nu_bar, 0.0);
  EXPECT_GT(frequency_from_gamma(1.0 / cd(1.0, -0.02)).mu_bar, 0.0);  // negative damping
}

TEST(ComplexFrequency, ForcingRatioAndErrors) {
  EXPECT_EQ(gamma_from_omega_ratio(2.0), cd(0.25));
  EXPECT_THROW(gamma_from_omega_ratio(0.0), std::invalid_argument);
  EXPECT_THROW(gamma_from_omega_ratio(-1.0), std::invalid_argument);
  EXPECT_THROW(gamma_from_omega_ratio(NAN), std::invalid_argument);
  EXPECT_THROW(frequency_from_gamma(0.0), std::invalid_argument);
  EXPECT_THROW(frequency_from_gamma(cd(NAN, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
