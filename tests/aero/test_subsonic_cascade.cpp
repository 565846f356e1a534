// Subsonic cascade (issue 16): the M -> 0 limit against Whitehead's incompressible code, the
// M^2 growth of the difference, the symmetry of the unstaggered cascade, the transformed
// kernel against an independent physical-frame modal sum, convergence, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "aero/cascade_pressure.hpp"
#include "aero/collocation_grid.hpp"
#include "aero/row_kernel.hpp"
#include "aero/subsonic_kernel.hpp"
#include "aero/subsonic_system.hpp"
#include "bladerow/aero/subsonic_cascade.hpp"
#include "bladerow/aero/subsonic_source.hpp"
#include "bladerow/aero/whitehead.hpp"
#include "subsonic_lattice.hpp"

namespace bladerow {
namespace {

using cdouble = std::complex<double>;

double relative_difference(const AeroCoefficients& a, const AeroCoefficients& b) {
  double num = 0.0, den = 0.0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      num = std::max(num, std::abs(a.motion(i, j) - b.motion(i, j)));
      den = std::max(den, std::abs(b.motion(i, j)));
    }
    num = std::max(num, std::abs(a.wake(i) - b.wake(i)));
    den = std::max(den, std::abs(b.wake(i)));
  }
  return num / den;
}

struct Case {
  double gap_chord, stagger_deg, k, beta, a;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {0.5, 0.0, 0.05, 0.3, 0.0},  {0.75, 34.4, 0.3, 2.0, -0.3}, {1.0, 60.0, 0.642, 4.5, 0.4},
      {2.0, 70.0, 1.2, 1.1, 0.0},  {1.0, 0.0, 3.0, 5.9, 0.2},    {0.534, 55.6, 0.5, 0.0, 0.0},
      {1.5, 20.0, 2.0, 3.14, 0.1}, {0.6, 45.0, 0.1, 6.0, -0.1},
  };
  return c;
}

CascadeGeometry geometry_of(const Case& c) {
  CascadeGeometry g;
  g.gap_chord = c.gap_chord;
  g.stagger = c.stagger_deg * M_PI / 180.0;
  return g;
}

TEST(SubsonicCascade, MachZeroIsWhitehead) {
  for (const Case& c : cases()) {
    const CascadeGeometry g = geometry_of(c);
    const AeroCoefficients ref = cascade_coefficients(g, c.k, c.beta, c.a);
    const AeroCoefficients got = subsonic_cascade_coefficients(g, c.k, c.beta, c.a, 0.0);
    EXPECT_LT(relative_difference(got, ref), 1e-8) << c.gap_chord << " " << c.stagger_deg;
  }
}

// The compressible correction is even in M (the equations depend on M^2 only):
// |l(M) - l(0)| = C M^2 (1 + O(M^2)). Slope of log|diff| against log M on M = 0.005 .. 0.02.
// Not uniform near beta = 0: the resonances lie at beta ~ +-s M k there, and where they
// bracket beta (the m = 0 mode cut on, beta = 0 for every M > 0) the difference grows like M.
TEST(SubsonicCascade, DifferenceGrowsAsMachSquared) {
  for (const Case& c : cases()) {
    const CascadeGeometry g = geometry_of(c);
    if (acoustic_resonances(g, c.k, 0.02).distance(c.beta) < 0.2) continue;
    const AeroCoefficients ref = cascade_coefficients(g, c.k, c.beta, c.a);
    std::vector<double> lm, ld;
    for (double m : {0.005, 0.01, 0.02}) {
      lm.push_back(std::log(m));
      ld.push_back(std::log(
          relative_difference(subsonic_cascade_coefficients(g, c.k, c.beta, c.a, m), ref)));
    }
    const double slope = (ld[2] - ld[0]) / (lm[2] - lm[0]);
    EXPECT_NEAR(slope, 2.0, 0.06) << c.gap_chord << " " << c.stagger_deg << " k=" << c.k;
  }
}

// Unstaggered: the mirror y -> -y maps blade n to blade -n, so l(beta) = l(2 pi - beta) for all
// six coefficients (the lift and h, the moment and alpha, the gust and w all change sign).
TEST(SubsonicCascade, UnstaggeredMirrorSymmetry) {
  CascadeGeometry g;
  g.gap_chord = 0.8;
  for (double mach : {0.3, 0.7, 0.9}) {
    for (double beta : {0.4, 1.9, 2.8}) {
      const AeroCoefficients a = subsonic_cascade_coefficients(g, 0.9, beta, 0.2, mach);
      const AeroCoefficients b =
          subsonic_cascade_coefficients(g, 0.9, 2.0 * M_PI - beta, 0.2, mach);
      EXPECT_LT(relative_difference(a, b), 1e-10) << mach << " " << beta;
    }
  }
}

TEST(SubsonicCascade, ConvergesInPressureModes) {
  for (std::size_t i = 0; i < cases().size(); i += 2) {
    const Case& c = cases()[i];
    const CascadeGeometry g = geometry_of(c);
    for (double mach : {0.5, 0.9}) {
      if (acoustic_resonances(g, c.k, mach).distance(c.beta) < 1e-3) continue;
      SubsonicOptions fine;
      fine.terms = 128;
      const AeroCoefficients ref = subsonic_cascade_coefficients(g, c.k, c.beta, c.a, mach, fine);
      const AeroCoefficients got = subsonic_cascade_coefficients(g, c.k, c.beta, c.a, mach);
      EXPECT_LT(relative_difference(got, ref), 1e-10) << c.gap_chord << " M=" << mach;
    }
  }
}

// -dP/dy on blade 0's chord line from the phased row of unit pressure jumps, summed over the
// pitchwise modes of the *physical* convected wave equation (roots chosen by causality,
// k -> k - i eps): with sigma = (beta + 2 pi m)/s, Omega = k + sigma sin xi,
// A = 1 - M^2 cos^2 xi, D = M^2 Omega^2 - A sigma^2, the axial wavenumbers
// gamma = (M^2 Omega cos xi -+ ...)/A, and the amplitude (i/s)(sigma cos xi - gamma sin xi)^2 /
// (A (gamma_d - gamma_u)). Independent of the transformation the library uses.
cdouble physical_gradient(double s, double xi, double k, double M, double beta, double x) {
  const double c = std::cos(xi), sn = std::sin(xi);
  cdouble sum = 0.0;
  const long modes = static_cast<long>(60.0 * s / (std::abs(x) * c * 2.0 * M_PI * 0.3)) + 50;
  for (long m = -modes; m <= modes; ++m) {
    const double sig = (beta + 2.0 * M_PI * m) / s;
    const test::AxialRoots roots = test::axial_roots(xi, k, M, sig);
    const cdouble g = x > 0.0 ? roots.down : roots.up;
    const cdouble v = sig * c - g * sn;
    sum += cdouble(0.0, 1.0 / s) * v * v / (roots.A * (roots.down - roots.up)) *
           std::exp(cdouble(0.0, 1.0) * (sig * sn + g * c) * x);
  }
  return sum;
}

TEST(SubsonicKernel, TransformedRowEqualsPhysicalModes) {
  for (double M : {0.3, 0.6, 0.9}) {
    for (double xi_deg : {0.0, 40.0, 70.0}) {
      const double s = 1.6, xi = xi_deg * M_PI / 180.0, k = 0.7, beta = 2.0;
      const detail::SubsonicFrame f = detail::subsonic_frame(s, xi, k, M);
      const double b2 = f.transformed_phase(beta);
      const detail::RowKernel K2(f.s2, f.xi2, b2);
      const detail::RowDifference r(f, b2);
      for (double x : {-1.7, -0.9, -0.3, 0.4, 1.1, 1.9}) {
        // dK''/dx by a fourth-order central difference (error ~1e-11 at these x).
        const double h = 1e-3;
        const cdouble d1 = (K2.full(x + h) - K2.full(x - h)) / (2.0 * h);
        const cdouble d2 = (K2.full(x + 2.0 * h) - K2.full(x - 2.0 * h)) / (4.0 * h);
        const cdouble dK = (4.0 * d1 - d2) / 3.0;
        const cdouble got = std::exp(cdouble(0.0, f.mu * x)) * (f.B * dK + r(x));
        const cdouble ref = physical_gradient(s, xi, k, M, beta, x);
        EXPECT_LT(std::abs(got - ref), 1e-8 * std::abs(ref)) << M << " " << xi_deg << " " << x;
      }
    }
  }
}

// The direct modal sum of docs/compressible.md (C3) mode by mode in complex arithmetic (the
// session-7 form: each mode's Helmholtz - Laplace difference, the stable expm1 form for
// |sigma| > 2 kappa, no recurrence, truncated at e^{-45}), without -B/(2 s'').
cdouble direct_row_difference(const detail::SubsonicFrame& f, double beta2, double t) {
  const double c = std::cos(f.xi2), n = std::sin(f.xi2), z = std::abs(t) * c;
  const double st = t > 0.0 ? 1.0 : -1.0, kap = f.kappa;
  auto factor = [&](double sigma, cdouble G) {
    const cdouble v = cdouble(0.0, sigma * c) + G * (st * n);
    return v * v / G;
  };
  const double sigma_max = std::max(1.5 * kap + 2.0 * M_PI / f.s2, 45.0 / z);
  const long m_lo = static_cast<long>(std::floor((-sigma_max * f.s2 - beta2) / (2.0 * M_PI)));
  const long m_hi = static_cast<long>(std::ceil((sigma_max * f.s2 - beta2) / (2.0 * M_PI)));
  cdouble sum(0.0);
  for (long m = m_lo; m <= m_hi; ++m) {
    const double sigma = (beta2 + 2.0 * M_PI * m) / f.s2, as = std::abs(sigma);
    const cdouble G = as >= kap ? cdouble(std::sqrt((as - kap) * (as + kap)), 0.0)
                                : cdouble(0.0, std::sqrt((kap - as) * (kap + as)));
    cdouble d;
    if (as > 2.0 * kap) {
      const double g = G.real(), delta = kap * kap / (as + g);
      const cdouble dN = -delta * (sigma * sigma * c * c / (g * as) + n * n);
      d = std::exp(-g * z) * dN + factor(sigma, as) * std::exp(-as * z) * std::expm1(delta * z);
    } else {
      d = std::exp(-G * z) * factor(sigma, G) - std::exp(-as * z) * factor(sigma, as);
    }
    sum += std::exp(cdouble(0.0, sigma * t * n)) * d;
  }
  return -f.B / (2.0 * f.s2) * sum;
}

// RowDifference (far modes in real arithmetic, per-phase mode constants, recurrences) against
// the direct mode-by-mode sum: M 0.1-0.9, k 0.05-3, s/c 0.5-2, stagger 0-70 deg, chord points
// down to 4e-4 from blade 0 (up to ~10^5 modes; the points within ~2/(8 kappa + 2 pi/s'') of
// blade 0 take the far modes' closed-form tail, lerch_tail.hpp, the others the direct sum), one
// phase 1e-6 from an acoustic resonance (two phases of one frame: the kept tail coefficients).
TEST(SubsonicKernel, RowDifferenceEqualsDirectModeSum) {
  struct K {
    double s, xi_deg, k, M, beta;
  };
  std::vector<K> ks = {{1.068, 55.6, 0.5, 0.7, 1.3}, {1.0, 0.0, 0.05, 0.3, 2.9},
                       {4.0, 70.0, 3.0, 0.9, 0.4},   {2.0, 30.0, 1.0, 0.5, 5.5},
                       {1.068, 55.6, 1.0, 0.7, 0.0}, {1.0, 0.0, 0.05, 0.1, 2.9},
                       {2.0, 35.0, 3.0, 0.5, 1.0},   {1.068, 55.6, 0.2, 0.9, 6.0}};
  {  // beside a resonance: beta = beta_+ + 1e-6 at s/c 0.534, 55.6 deg, k = 1, M = 0.7
    CascadeGeometry g;
    g.gap_chord = 0.534;
    g.stagger = 55.6 * M_PI / 180.0;
    const AcousticResonances res = acoustic_resonances(g, 1.0, 0.7);
    ks.push_back({1.068, 55.6, 1.0, 0.7, res.betas.front() + 1e-6});
  }
  for (const K& c : ks) {
    const detail::SubsonicFrame f = detail::subsonic_frame(c.s, c.xi_deg * M_PI / 180.0, c.k, c.M);
    const double b2 = f.transformed_phase(c.beta);
    const detail::RowDifference row(f, b2);
    std::vector<cdouble> got, ref;
    double scale = 0.0;
    for (double t :
         {-1.9, -0.7, -0.15, -0.05, -2e-3, -4e-4, 5e-4, 3e-3, 0.02, 0.1, 0.3, 1.2, 1.999}) {
      // (at s/c 2, 70 deg, M = 0.9 these would need more than the kernel's 400,000 modes)
      if (c.s > 2.0 && std::abs(t) < 1e-3) continue;
      got.push_back(row(t));
      ref.push_back(direct_row_difference(f, b2, t));
      scale = std::max(scale, std::abs(ref.back()));
    }
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_LT(std::abs(got[i] - ref[i]), 1e-12 * scale) << c.M << " " << c.k << " " << i;
    }
  }
}

// The collocation pairs' and end points' values of the antiderivative of a piecewise
// interpolant, through PanelIntegral (flat interpolation and integration) and chebyshev_sums at
// the kept points (add_pair_values, end_values), against PanelSeries(values).integral()
// evaluated by PanelSeries::operator() (Clenshaw) at every point, on the layouts of three
// frames.
TEST(SubsonicSystem, PairValuesEqualSeriesEvaluation) {
  for (double M : {0.3, 0.7, 0.9}) {
    const detail::SubsonicFrame f = detail::subsonic_frame(1.068, 55.6 * M_PI / 180.0, 0.8, M);
    const detail::PanelLayout layout = detail::other_blades_layout(f);
    const std::vector<double> t = detail::PanelSeries::nodes(layout.nodes, 2.0);
    std::vector<cdouble> v(t.size());
    for (std::size_t j = 0; j < t.size(); ++j) {
      v[j] = cdouble(std::cos(3.0 * t[j]) / (1.5 + t[j]), std::sin(M * t[j] * t[j]));
    }
    const detail::PanelSeries rho = detail::PanelSeries(v, layout.nodes, 2.0).integral();
    detail::PanelIntegral flat;
    flat.assign(v.data(), layout.nodes, 2.0);
    for (int terms : {12, 31}) {
      const detail::CollocationGrid& grid = detail::collocation_grid(terms);
      Eigen::VectorXcd rho0(terms);
      for (int j = 0; j < terms; ++j) rho0(j) = cdouble(0.1 * j, -0.05 * j);
      Eigen::MatrixXcd C = Eigen::MatrixXcd::Constant(terms, terms, cdouble(0.25, -1.0));
      Eigen::MatrixXcd ref = C;
      for (int j = 0; j < terms; ++j) {
        for (int i = 0; i < terms; ++i) ref(i, j) += 0.7 * (rho(grid.x(i) - grid.x(j)) - rho0(j));
      }
      detail::add_pair_values(flat, layout, grid, rho0, 0.7, C);
      EXPECT_LT((C - ref).cwiseAbs().maxCoeff(), 1e-13 * ref.cwiseAbs().maxCoeff()) << M;
      std::vector<cdouble> ends;
      detail::end_values(flat, layout, grid, ends);
      ASSERT_EQ(ends.size(), static_cast<std::size_t>(terms + 1));
      double scale = 0.0, err = 0.0;
      for (int j = 0; j <= terms; ++j) {
        const cdouble r = rho(j < terms ? -1.0 - grid.x(j) : -2.0);
        scale = std::max(scale, std::abs(r));
        err = std::max(err, std::abs(ends[j] - r));
      }
      EXPECT_LT(err, 1e-13 * scale) << M;
    }
  }
}

// chebyshev_sums (T_k's recurrence beside the sum, a block of points at a time) against
// ChebSeries::operator() (Clenshaw), at points spread over [-1, 1] including both ends, for
// short and long series.
TEST(SubsonicSystem, ChebyshevSumsEqualClenshaw) {
  for (int n : {1, 2, 3, 17, 64}) {
    std::vector<cdouble> values(std::max(n, 2));
    for (std::size_t j = 0; j < values.size(); ++j) {
      values[j] = cdouble(std::cos(1.3 * j + 0.2), std::sin(0.7 * j * j - 1.0));
    }
    detail::ChebSeries series(values, 1.0);
    std::vector<cdouble> c = series.coefficients();
    c.resize(n);  // n = 1: the constant alone
    std::vector<double> cr(n), ci(n);
    for (int k = 0; k < n; ++k) cr[k] = c[k].real(), ci[k] = c[k].imag();
    std::vector<double> u;
    for (int q = 0; q <= 20; ++q) u.push_back(-1.0 + 0.1 * q);
    while (u.size() % detail::kChebBlock != 0) u.push_back(0.37);
    std::vector<double> sr(u.size()), si(u.size());
    detail::chebyshev_sums(u.data(), static_cast<int>(u.size()), cr.data(), ci.data(), n, sr.data(),
                           si.data());
    double scale = 0.0;
    for (const cdouble& x : c) scale += std::abs(x);
    for (std::size_t q = 0; q < u.size(); ++q) {
      cdouble ref = c[0];  // Clenshaw on the truncated coefficients
      if (n > 1) {
        cdouble b1(0.0), b2(0.0);
        for (int k = n - 1; k >= 1; --k) {
          const cdouble b0 = 2.0 * u[q] * b1 - b2 + c[k];
          b2 = b1;
          b1 = b0;
        }
        ref = u[q] * b1 - b2 + c[0];
      }
      EXPECT_LT(std::abs(cdouble(sr[q], si[q]) - ref), 1e-14 * scale) << n << " " << u[q];
    }
    if (n == static_cast<int>(values.size())) {  // the full series: operator() itself
      for (std::size_t q = 0; q <= 20; ++q) {
        EXPECT_LT(std::abs(cdouble(sr[q], si[q]) - series(u[q])), 1e-14 * scale) << n;
      }
    }
  }
}

// steady_operator (RowKernelPairs, kept per geometry) against steady_row_operator
// (RowKernel::regular_block) for several lattices, phases and grids.
TEST(SubsonicSystem, SteadyOperatorEqualsRowOperator) {
  for (double s : {0.6, 1.068, 3.0}) {
    for (double xi : {0.0, 1.1}) {
      for (double beta : {0.0, 0.3, 3.5}) {
        for (int terms : {16, 40}) {
          const detail::CollocationGrid& grid = detail::collocation_grid(terms);
          const detail::RowKernel kernel(s, xi, beta);
          const Eigen::MatrixXcd ref = detail::steady_row_operator(grid, kernel);
          const Eigen::MatrixXcd got = detail::steady_operator(grid, kernel);
          EXPECT_LT((got - ref).cwiseAbs().maxCoeff(), 1e-13 * ref.cwiseAbs().maxCoeff())
              << s << " " << xi << " " << beta << " " << terms;
        }
      }
    }
  }
}

// subsonic_upstream (beta-independent parts kept, near block on RowKernelPairs) against
// upstream_functional, several lattices, phases, frequencies (the near rule changes with k).
TEST(SubsonicSystem, UpstreamEqualsUpstreamFunctional) {
  for (double s : {0.6, 1.068, 3.0}) {
    for (double xi : {0.0, 1.1}) {
      for (double k : {0.05, 0.9, 6.0}) {
        for (double beta : {0.0, 2.0, 5.9}) {
          const detail::CollocationGrid& grid = detail::collocation_grid(24);
          const detail::RowKernel kernel(s, xi, beta);
          const Eigen::VectorXcd ref = detail::upstream_functional(grid, kernel, k);
          const Eigen::VectorXcd got = detail::subsonic_upstream(grid, kernel, k);
          EXPECT_LT((got - ref).cwiseAbs().maxCoeff(), 1e-13 * ref.cwiseAbs().maxCoeff())
              << s << " " << xi << " " << k << " " << beta;
        }
      }
    }
  }
}

TEST(SubsonicCascade, MachOutsideSubsonicRangeIsRejected) {
  CascadeGeometry g;
  for (double bad : {1.0, 1.2, -0.1, std::nan("")}) {
    try {
      subsonic_cascade_coefficients(g, 0.5, 1.0, 0.0, bad);
      ADD_FAILURE() << "accepted mach = " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("mach"), std::string::npos) << e.what();
    }
  }
}

// check_subsonic_domain: the transformed frequency k / B^2 against the domain's k limit (40),
// over a range too (k_max); M outside [0, 1) named; and the coefficients refuse exactly where
// the check fails.
TEST(SubsonicCascade, DomainCheckOfTheTransformedLattice) {
  CascadeGeometry g;
  const double m = 0.5, b2 = 1.0 - m * m;  // k / B^2 = 40 at k = 30
  EXPECT_TRUE(check_subsonic_domain(g, 29.0, 0.0, m).ok);
  EXPECT_TRUE(check_subsonic_domain(g, 1.0, 0.0, m, {}, 0.99 * 40.0 * b2).ok);
  for (const DomainCheck& c :
       {check_subsonic_domain(g, 31.0, 0.0, m), check_subsonic_domain(g, 1.0, 0.0, m, {}, 31.0),
        check_subsonic_domain(g, 1.0, 0.0, 1.2)}) {
    EXPECT_FALSE(c.ok);
    EXPECT_EQ(c.field, "mach");
    EXPECT_NE(c.message.find("mach = "), std::string::npos) << c.message;
  }
  EXPECT_NE(check_subsonic_domain(g, 31.0, 0.0, m).message.find("transformed lattice"),
            std::string::npos);
  EXPECT_NO_THROW(subsonic_cascade_coefficients(g, 29.0, 1.0, 0.0, m));
  EXPECT_THROW(subsonic_cascade_coefficients(g, 31.0, 1.0, 0.0, m), std::invalid_argument);
}

TEST(SubsonicCascade, TableSourceIsTheDirectCoefficients) {
  CascadeGeometry g;
  g.gap_chord = 0.534;
  g.stagger = 55.6 * M_PI / 180.0;
  const auto source = subsonic_aero(g, 8, 0.1, 0.5);
  const AeroTable t = source(0.4);
  ASSERT_EQ(t.size(), 8);
  EXPECT_EQ(t.elastic_axis, 0.1);
  for (int r = 0; r < 8; ++r) {
    const AeroCoefficients c = subsonic_cascade_coefficients(g, 0.4, 2.0 * M_PI * r / 8, 0.1, 0.5);
    EXPECT_LT(relative_difference(t.per_r[r], c), 1e-15) << r;
  }
  EXPECT_THROW(subsonic_aero(g, 8, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(subsonic_aero(g, 0, 0.0, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
