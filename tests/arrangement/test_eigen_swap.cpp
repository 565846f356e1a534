// Swap evaluations of the least-stable objective (arrangement/eigen_swap.hpp) against fresh
// dense re-solves of the swapped rows (statistics/row_spectrum.hpp's zgeev path, and the
// E-matrix path's Eigen::ComplexEigenSolver for one row): many swaps, coupled and torsion-only.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arrangement/cluster_expansion.hpp"
#include "arrangement/hierarchical_sweep.hpp"
#include "arrangement/root_inclusion.hpp"
#include "arrangement_rows.hpp"
#include "bladerow/arrangement/eigen_swap.hpp"
#include "bladerow/solvers/eigen_solve.hpp"

namespace bladerow {
namespace {

using arrangement_test::kFlutterK;
using arrangement_test::swapped;

int argmax_mu(const Eigen::VectorXcd& gamma) {
  int best = 0;
  for (int j = 1; j < gamma.size(); ++j) {
    if (frequency_from_gamma(gamma(j)).mu_bar > frequency_from_gamma(gamma(best)).mu_bar) best = j;
  }
  return best;
}

int nearest(const Eigen::VectorXcd& gamma, std::complex<double> z) {
  int best = 0;
  for (int j = 1; j < gamma.size(); ++j) {
    if (std::abs(gamma(j) - z) < std::abs(gamma(best) - z)) best = j;
  }
  return best;
}

// `swaps` swaps, half of them moving the blade of lowest omega_alpha (where the least stable
// mode of a torsionally mistuned row tends to sit): each evaluated by AllRoots (certified,
// equal to the dense re-solve to 1e-8) and by Candidates (a lower bound, equal on most). Returns
// how often the least stable mode of the swapped row is another mode than the current one.
int check_swaps(const BladeRow& row, double k, int swaps, std::uint64_t seed) {
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(row.size(), 0.0, k);
  const PhysicalAero aero = physical_aero(row, table, k);
  const EigenSwapState state(row, table, aero);
  EXPECT_NEAR(state.max_mu_bar(), dense_max_mu_bar(row, table, aero), 1e-12);
  int weakest = 0;
  for (int s = 1; s < row.size(); ++s) {
    if (row.blades[s].omega_alpha < row.blades[weakest].omega_alpha) weakest = s;
  }
  const int top = argmax_mu(state.eigenvalues());
  EigenSwapOptions candidates;
  EigenSwapOptions all;
  all.all_roots = true;
  int changed = 0;
  int missed = 0;
  const std::uint64_t key = sample_seed(seed, 0);
  for (int i = 0; i < swaps; ++i) {
    const int n = row.size();
    int a = static_cast<int>(counter_uniform({key, static_cast<std::uint64_t>(i), 0, 0}) * n) % n;
    int b = static_cast<int>(counter_uniform({key, static_cast<std::uint64_t>(i), 1, 0}) * n) % n;
    if (i % 2 == 0) a = weakest;
    if (a == b) b = (a + 1 + i) % n;
    const double reference = dense_max_mu_bar(swapped(row, a, b), table, aero);
    const EigenSwapResult c = state.evaluate_swap(a, b, candidates);
    EXPECT_TRUE(c.converged) << "swap " << a << " <-> " << b;
    EXPECT_FALSE(c.certified);
    // Candidates: exact eigenvalues, so never above the dense maximum; equal unless the new
    // least stable mode was not among the candidates.
    EXPECT_LE(c.mu_bar, reference + 1e-10) << "candidates, swap " << a << " <-> " << b;
    if (std::abs(c.mu_bar - reference) > 1e-8) ++missed;
    const EigenSwapResult r = state.evaluate_swap(a, b, all);
    EXPECT_TRUE(r.certified) << "swap " << a << " <-> " << b << " trace " << r.trace_error;
    EXPECT_NEAR(r.mu_bar, reference, 1e-8) << "all roots, swap " << a << " <-> " << b;
    // The certificate's own bound holds against the dense value (its rounding: 1e-12).
    EXPECT_LE(r.error_bound, all.mu_tolerance);
    EXPECT_LE(std::abs(r.mu_bar - reference), r.error_bound + 1e-12)
        << "swap " << a << " <-> " << b;
    if (nearest(state.eigenvalues(), r.gamma) != top) ++changed;
  }
  EXPECT_LE(missed, swaps / 8) << "Candidates missed the least stable mode too often";
  return changed;
}

TEST(EigenSwap, CoupledRotor12With56MeasuredBladesEqualsDenseResolve) {
  const BladeRow row = arrangement_test::measured_row(56, DofModel::Coupled, 0.01, 0.0, 11);
  const int changed = check_swaps(row, kFlutterK, 16, 5);
  EXPECT_GT(changed, 0) << "no swap moved the least stable mode to another one";
}

TEST(EigenSwap, CoupledWithMassScatterAndDampingEqualsDenseResolve) {
  const BladeRow row = arrangement_test::measured_row(24, DofModel::Coupled, 0.02, 0.01, 12, 0.002);
  check_swaps(row, 0.4, 12, 6);
}

TEST(EigenSwap, TorsionOnly97BladesEqualsDenseResolve) {
  const BladeRow row = arrangement_test::measured_row(97, DofModel::TorsionOnly, 0.01, 0.0, 13);
  const int changed = check_swaps(row, kFlutterK, 12, 7);
  EXPECT_GT(changed, 0);
}

// The state's decomposition against the independent E-matrix solver (Eigen's
// ComplexEigenSolver on eq. (10)-(11) literally).
TEST(EigenSwap, StateMatchesTheEMatrixPath) {
  const BladeRow row = arrangement_test::measured_row(12, DofModel::Coupled, 0.01, 0.01, 14);
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(12, 0.0, kFlutterK);
  const EigenSwapState state(row, table, physical_aero(row, table, kFlutterK));
  const EigenResult e = eigen_e_matrix(row, table);
  EXPECT_NEAR(state.max_mu_bar(), e.least_stable().frequency.mu_bar, 1e-10);
  const BladeRow sw = swapped(row, 2, 9);
  EigenSwapOptions all;
  all.all_roots = true;
  EXPECT_NEAR(state.evaluate_swap(2, 9, all).mu_bar,
              eigen_e_matrix(sw, table).least_stable().frequency.mu_bar, 1e-9);
}

// Two slots holding equal blades: no DOF of the swap is active (dM = dK = 0), the swapped row
// is the current one, and both modes must return its dense value (certified for AllRoots).
TEST(EigenSwap, SwapOfEqualBladesIsTheDenseValueOfTheRow) {
  BladeRow row = arrangement_test::measured_row(16, DofModel::Coupled, 0.01, 0.01, 16);
  row.blades[9] = row.blades[3];
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(16, 0.0, kFlutterK);
  const PhysicalAero aero = physical_aero(row, table, kFlutterK);
  const EigenSwapState state(row, table, aero);
  const double reference = dense_max_mu_bar(swapped(row, 3, 9), table, aero);
  EigenSwapOptions all;
  all.all_roots = true;
  for (const EigenSwapOptions& o : {EigenSwapOptions{}, all}) {
    const EigenSwapResult r = state.evaluate_swap(3, 9, o);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.certified, o.all_roots);
    EXPECT_NEAR(r.mu_bar, reference, 1e-10);
    EXPECT_NEAR(frequency_from_gamma(r.gamma).mu_bar, reference, 1e-10);
  }
  // A swap of the copy with a third blade moves it (all four DOFs active: mu differs too).
  EXPECT_NEAR(state.evaluate_swap(3, 5, all).mu_bar,
              dense_max_mu_bar(swapped(row, 3, 5), table, aero), 1e-8);
}

// Many swaps, certified by root inclusion (AllRoots), against the dense re-solve: coupled with
// mass scatter (4 active DOFs) and torsion-only, every pair of a short window of slots.
TEST(EigenSwap, AllRootsCertificateOnManySwapsEqualsDenseResolve) {
  struct Case {
    int n;
    DofModel dof;
    double sigma_mu;
    std::uint64_t seed;
  };
  for (const Case& c :
       {Case{20, DofModel::Coupled, 0.01, 31}, Case{45, DofModel::TorsionOnly, 0.0, 32}}) {
    const BladeRow row = arrangement_test::measured_row(c.n, c.dof, 0.01, c.sigma_mu, c.seed);
    Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
    const AeroTable& table = p.aero.table(c.n, 0.0, kFlutterK);
    const PhysicalAero aero = physical_aero(row, table, kFlutterK);
    const EigenSwapState state(row, table, aero);
    EigenSwapOptions all;
    all.all_roots = true;
    for (int a = 0; a < 8; ++a) {
      for (int b = a + 1; b < 8; ++b) {
        const int sb = (b * 7) % c.n;
        if (sb == a) continue;
        const double reference = dense_max_mu_bar(swapped(row, a, sb), table, aero);
        const EigenSwapResult r = state.evaluate_swap(a, sb, all);
        ASSERT_TRUE(r.certified) << c.n << ": " << a << " <-> " << sb;
        EXPECT_NEAR(r.mu_bar, reference, 1e-8) << c.n << ": " << a << " <-> " << sb;
        EXPECT_LE(std::abs(r.mu_bar - reference), r.error_bound + 1e-12);
        EXPECT_GE(r.evaluations, c.n * dofs_per_blade(c.dof));  // every root stepped at least once
      }
    }
  }
}

// The certificate must fail where it cannot hold: one sweep from the first-order starts does
// not enclose the roots of a swap that moves the weakest blade (a mode localised on it moves by
// far more than its Newton disc allows), and max_iterations caps the sweeps.
TEST(EigenSwap, AllRootsCertificateFailsAfterOneSweep) {
  const BladeRow row = arrangement_test::measured_row(24, DofModel::Coupled, 0.02, 0.01, 12);
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(24, 0.0, kFlutterK);
  const EigenSwapState state(row, table, physical_aero(row, table, kFlutterK));
  int weakest = 0;
  for (int s = 1; s < row.size(); ++s) {
    if (row.blades[s].omega_alpha < row.blades[weakest].omega_alpha) weakest = s;
  }
  EigenSwapOptions one;
  one.all_roots = true;
  one.max_iterations = 1;
  const EigenSwapResult r = state.evaluate_swap(weakest, (weakest + 12) % 24, one);
  EXPECT_FALSE(r.certified);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_GT(r.error_bound, one.mu_tolerance);
}

// The inclusion theorems (root_inclusion.hpp) on a polynomial with known roots, p'/p(z) =
// sum_k 1/(z - zeta_k) evaluated directly: approximations near every root are certified and
// the bound holds; two approximations of the same root (another root missed) share that root,
// so their discs overlap and nothing is certified; a disc across the cut gamma <= 0 is refused.
TEST(EigenSwap, RootInclusionCertifiesOnlyACompleteSetOfDiscs) {
  using cd = std::complex<double>;
  const std::vector<cd> roots = {{1.0, 0.01}, {1.02, -0.003}, {0.97, 0.004}, {7.8, 0.05}};
  // A fresh check of the Newton discs at z (p'/p from the roots).
  auto check_at = [&](const std::vector<cd>& z, std::vector<char>& need) {
    std::vector<detail::InclusionDisc> d;
    std::vector<cd> lpp;
    for (const cd& x : z) {
      cd sum = 0.0;
      for (const cd& r : roots) sum += 1.0 / (x - r);
      lpp.push_back(sum);
      d.push_back({x, detail::newton_radius(static_cast<int>(roots.size()), sum, x)});
    }
    need.assign(z.size(), 1);
    detail::InclusionWork work;
    return detail::check_inclusion(d, lpp, 1e-10, need, work);
  };
  std::vector<cd> z;
  for (std::size_t k = 0; k < roots.size(); ++k) z.push_back(roots[k] + cd(3e-9, -2e-9 * k));
  std::vector<char> need;
  const detail::InclusionCheck good = check_at(z, need);
  double truth = -1.0;
  for (const cd& r : roots) truth = std::max(truth, frequency_from_gamma(r).mu_bar);
  EXPECT_TRUE(good.enclosed);
  EXPECT_TRUE(good.certified);
  EXPECT_LE(std::abs(good.mu_bar - truth), good.error_bound);
  EXPECT_LE(good.error_bound, 1e-10);
  // The root of largest mu_bar (1 + 0.01i) missed: a second approximation of 0.97 + 0.004i.
  std::vector<cd> missed = z;
  missed[0] = roots[2] + cd(-4e-9, 1e-9);
  const detail::InclusionCheck bad = check_at(missed, need);
  EXPECT_FALSE(bad.enclosed);
  EXPECT_FALSE(bad.certified);
  EXPECT_TRUE(need[0] || need[2]);
  EXPECT_LT(bad.mu_bar, truth - 1e-3);  // the value it would report is wrong: refused rightly
  // An approximation on the negative real axis: mu_bar jumps across the cut.
  std::vector<cd> cut = z;
  cut[3] = cd(-0.5, 1e-12);
  EXPECT_FALSE(check_at(cut, need).certified);
}

// The hierarchical sums (cluster_expansion.hpp) against direct O(n^2) sums: sources on two
// curves (like a row's two branches), targets beside them, a few displaced far off; for every
// target and charge set, far field (local expansions) + near field (direct) is within the
// truncation bound (+ the rounding of the direct near sums), and the bound falls with p.
TEST(EigenSwap, HierarchicalSumsStayWithinTheirTruncationBounds) {
  using cd = std::complex<double>;
  const std::size_t n = 600;
  const std::uint64_t key = sample_seed(41, 0);
  auto draw = [&](std::size_t j, std::uint64_t c) {
    return counter_uniform({key, static_cast<std::uint64_t>(j), c, 0});
  };
  std::vector<double> xr(n), xi(n), zr(n), zi(n), qr(n), qi(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double s = draw(j, 0);
    xr[j] = j % 2 ? 0.3 + 0.1 * s : 0.5 + 0.05 * s;
    xi[j] = j % 2 ? 0.01 * s * s : -0.02 * s;
    zr[j] = xr[j] + 1e-5 * (draw(j, 1) - 0.5) + (j % 61 == 0 ? 0.03 : 0.0);
    zi[j] = xi[j] + 1e-5 * (draw(j, 2) - 0.5);
    qr[j] = draw(j, 3) - 0.5;
    qi[j] = draw(j, 4) - 0.5;
  }
  const detail::ClusterTree tree = detail::build_cluster_tree(zr.data(), zi.data(), n);
  const std::size_t size = tree.index.size();
  std::vector<double> tzr(size, detail::kPad), tzi(size, 0.0), txr(size, detail::kPad),
      txi(size, 0.0), tqr(size, 0.0), tqi(size, 0.0), one(size, 0.0), zero(size, 0.0);
  for (std::size_t k = 0; k < size; ++k) {
    const std::size_t j = tree.index[k];
    if (j == detail::kNoIndex) continue;
    tzr[k] = zr[j], tzi[k] = zi[j], txr[k] = xr[j], txi[k] = xi[j];
    tqr[k] = qr[j], tqi[k] = qi[j], one[k] = 1.0;
  }
  const detail::NodeGeometry gz = detail::node_geometry(tree, tzr.data(), tzi.data());
  const detail::NodeGeometry gx = detail::node_geometry(tree, txr.data(), txi.data());
  double previous = std::numeric_limits<double>::infinity();
  for (int p : {4, 12, 20}) {
    const detail::Multipoles mp = detail::build_multipoles(
        tree, gx, txr.data(), txi.data(), {tqr.data(), one.data()}, {tqi.data(), zero.data()}, p);
    const detail::FarField far = detail::far_field(tree, gx, mp, gz);
    EXPECT_GT(far.admissible_pairs, 0);
    std::vector<double> relative;  // bound / |value| per target and set
    for (std::size_t l = 0; l < tree.leaves.size(); ++l) {
      const std::size_t id = static_cast<std::size_t>(tree.leaves[l]);
      for (std::size_t k = tree.nodes[id].begin; k < tree.nodes[id].end; ++k) {
        if (tree.index[k] == detail::kNoIndex) continue;
        const cd z(tzr[k], tzi[k]);
        cd value[2], deriv[2];
        detail::far_sums(far, l, z, gz.center[id], gz.radius[id], value, deriv);
        double near0 = 0.0, near1 = 0.0;  // sum |terms| of the near sums (their rounding)
        for (std::size_t q = far.near_begin[l]; q < far.near_begin[l + 1]; ++q) {
          const detail::ClusterNode& s = tree.nodes[static_cast<std::size_t>(far.near[q])];
          for (std::size_t j = s.begin; j < s.end; ++j) {
            if (tree.index[j] == detail::kNoIndex) continue;
            const cd t = 1.0 / (cd(txr[j], txi[j]) - z);
            for (int set = 0; set < 2; ++set) {
              const cd c = set == 0 ? cd(tqr[j], tqi[j]) : cd(1.0);
              value[set] += c * t;
              deriv[set] += c * t * t;
            }
            near0 += std::abs(t);
            near1 += std::norm(t);
          }
        }
        for (int set = 0; set < 2; ++set) {
          cd v = 0.0, d = 0.0;
          for (std::size_t j = 0; j < n; ++j) {
            const cd t = 1.0 / (cd(xr[j], xi[j]) - z);
            const cd c = set == 0 ? cd(qr[j], qi[j]) : cd(1.0);
            v += c * t;
            d += c * t * t;
          }
          EXPECT_LE(std::abs(value[set] - v), far.bound0[l * 2 + set] + 1e-14 * near0) << p;
          EXPECT_LE(std::abs(deriv[set] - d), far.bound1[l * 2 + set] + 1e-14 * near1) << p;
          relative.push_back(far.bound0[l * 2 + set] / std::abs(v));
        }
      }
    }
    // The median bound: a truncation bound falls with p.
    std::nth_element(relative.begin(), relative.begin() + relative.size() / 2, relative.end());
    const double median = relative[relative.size() / 2];
    EXPECT_LT(median, previous) << p;
    previous = median;
  }
  EXPECT_LT(previous, 1e-5);  // p = 20 (measured: 1.1e-6; 5.7e-5 at p = 12, 3.5e-3 at p = 4)
}

// bounded_log_derivative (hierarchical_sweep.hpp): perturbing G, G' and the pole sum by errors
// within the given bounds moves p'/p by no more than the bound it returns; a bound that may
// make det S vanish is refused (infinite).
TEST(EigenSwap, BoundedLogDerivativeCoversPerturbedSums) {
  using cd = std::complex<double>;
  const std::array<cd, 4> g = {cd(0.3, -0.1), cd(0.02, 0.05), cd(-0.04, 0.01), cd(0.5, 0.2)};
  const std::array<cd, 4> gp = {cd(1.5, 0.3), cd(-0.2, 0.1), cd(0.1, 0.4), cd(2.0, -1.0)};
  const std::array<cd, 4> dm = {cd(0.0), cd(0.0), cd(0.0), cd(0.0)};
  const std::array<cd, 2> dk = {cd(0.8), cd(-0.8)};
  const cd z(0.45, 0.01);
  const cd sum(3.0, -1.0);
  const std::array<double, 4> none = {0.0, 0.0, 0.0, 0.0};
  const detail::BoundedValue exact =
      detail::bounded_log_derivative(g, gp, none, none, sum, 0.0, dm, dk, z);
  EXPECT_EQ(exact.error, 0.0);
  const std::array<double, 4> eg = {1e-4, 2e-4, 1e-4, 3e-4};
  const std::array<double, 4> egp = {5e-4, 1e-4, 2e-4, 1e-4};
  const std::uint64_t key = sample_seed(42, 0);
  for (std::uint64_t trial = 0; trial < 64; ++trial) {
    auto phase = [&](std::uint64_t c) {
      return std::polar(1.0, 6.283185307179586 * counter_uniform({key, trial, c, 0}));
    };
    std::array<cd, 4> g2 = g, gp2 = gp;
    for (std::size_t e = 0; e < 4; ++e) {
      g2[e] += eg[e] * phase(e);
      gp2[e] += egp[e] * phase(4 + e);
    }
    const cd sum2 = sum + 1e-5 * phase(9);
    const detail::BoundedValue b =
        detail::bounded_log_derivative(g2, gp2, eg, egp, sum2, 1e-5, dm, dk, z);
    ASSERT_TRUE(std::isfinite(b.error));
    EXPECT_LE(std::abs(b.value - exact.value), b.error * (1.0 + 1e-9)) << trial;
  }
  const std::array<double, 4> huge = {10.0, 10.0, 10.0, 10.0};
  const detail::BoundedValue refused =
      detail::bounded_log_derivative(g, gp, huge, huge, sum, 0.0, dm, dk, z);
  EXPECT_TRUE(std::isinf(refused.error));
}

// AllRoots with the hierarchical first sweep forced at small n (hierarchical_min_size = 1):
// certified and equal to the dense re-solve to 1e-8 on many swaps (coupled: r = 2 of 4 DOFs;
// torsion-only, N = 97), many roots proven by the sweep's discs (truncation bound included);
// with order 1 the bounds are too wide for most discs, those roots fall back to exact steps,
// and the result is still certified and equal.
TEST(EigenSwap, HierarchicalSweepEqualsDenseResolve) {
  struct Case {
    int n;
    DofModel dof;
    std::uint64_t seed;
  };
  for (const Case& c : {Case{48, DofModel::Coupled, 51}, Case{97, DofModel::TorsionOnly, 52}}) {
    const BladeRow row = arrangement_test::measured_row(c.n, c.dof, 0.01, 0.0, c.seed);
    Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
    const AeroTable& table = p.aero.table(c.n, 0.0, kFlutterK);
    const PhysicalAero aero = physical_aero(row, table, kFlutterK);
    const EigenSwapState state(row, table, aero);
    int weakest = 0;
    for (int s = 1; s < c.n; ++s) {
      if (row.blades[s].omega_alpha < row.blades[weakest].omega_alpha) weakest = s;
    }
    EigenSwapOptions fast;
    fast.all_roots = true;
    fast.hierarchical_min_size = 1;
    EigenSwapOptions coarse = fast;
    coarse.hierarchical_order = 1;
    const int roots = c.n * dofs_per_blade(c.dof);
    int proven = 0;
    int proven_coarse = 0;
    for (int i = 0; i < 10; ++i) {
      const int a = i % 2 == 0 ? weakest : (5 * i) % c.n;
      int b = (a + 3 + 11 * i) % c.n;
      if (b == a) b = (a + 1) % c.n;
      const double reference = dense_max_mu_bar(swapped(row, a, b), table, aero);
      for (const EigenSwapOptions* o : {&fast, &coarse}) {
        const EigenSwapResult r = state.evaluate_swap(a, b, *o);
        ASSERT_TRUE(r.certified) << c.n << ": " << a << " <-> " << b;
        EXPECT_NEAR(r.mu_bar, reference, 1e-8) << c.n << ": " << a << " <-> " << b;
        EXPECT_LE(std::abs(r.mu_bar - reference), r.error_bound + 1e-12);
        EXPECT_LE(r.hierarchical_discs, roots);
        (o == &fast ? proven : proven_coarse) += r.hierarchical_discs;
      }
    }
    EXPECT_GT(proven, 10 * roots / 4) << c.n;  // the sweep proves many discs ...
    EXPECT_LT(proven_coarse, proven) << c.n;   // ... fewer when its bounds are wide
  }
}

TEST(EigenSwap, RejectsBadSlotsAndMismatchedAero) {
  const BladeRow row = arrangement_test::measured_row(8, DofModel::Coupled, 0.01, 0.0, 15);
  Problem p(row, AeroSource::whitehead(test::rotor12::geometry()));
  const AeroTable& table = p.aero.table(8, 0.0, kFlutterK);
  const EigenSwapState state(row, table, physical_aero(row, table, kFlutterK));
  EXPECT_THROW(state.evaluate_swap(0, 8, {}), std::invalid_argument);
  EXPECT_THROW(state.evaluate_swap(3, 3, {}), std::invalid_argument);
  EigenSwapOptions order;
  order.hierarchical_order = 41;
  EXPECT_THROW(state.evaluate_swap(0, 1, order), std::invalid_argument);
  const BladeRow other = arrangement_test::measured_row(8, DofModel::TorsionOnly, 0.01, 0.0, 15);
  EXPECT_THROW(EigenSwapState(other, table, physical_aero(row, table, kFlutterK)),
               std::invalid_argument);
}

}  // namespace
}  // namespace bladerow
