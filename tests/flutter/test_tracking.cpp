// (b) Branch tracking: continuity invariants and grid independence.
//  * A tuned row's modes are pure travelling waves, so each tracked branch must keep its wave
//    number r at every k (the dense E-matrix solver returns them in arbitrary order).
//  * Decoupled blades (isolated-airfoil table, every blade different): each branch must stay on
//    its blade, although eigenvalues of different blades pass close to each other.
//  * A coarse grid and a fine grid containing it must follow the same branches: at every coarse
//    k, branch b has the same eigenvalue in both loci (no jump on either grid).
//  * Alternating mistuning couples only r and r + N/2: the pair must not change along a branch.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "bladerow/flutter/root_locus.hpp"
#include "bladerow/solvers/tuned.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "flutter_models.hpp"
#include "support/rotor12.hpp"

namespace bladerow {
namespace {

namespace r12 = test::rotor12;

RootLocusOptions locus_options(int points, EigenBackend backend = EigenBackend::DenseEMatrix) {
  RootLocusOptions o;
  o.k_min = 0.3;
  o.k_max = 3.0;
  o.k_points = points;
  o.eigen = make_eigen_strategy(backend);
  return o;
}

TEST(Tracking, TunedBranchesKeepTheirTravellingWave) {
  const BladeRow row = r12::row(DofModel::TorsionOnly);
  RootLocusOptions o = locus_options(12);
  const RootLocus locus = compute_root_locus(row, r12::aero(), o);
  ASSERT_EQ(locus.branches, r12::kBlades);
  std::set<int> waves;
  for (int b = 0; b < locus.branches; ++b) {
    const int r = locus.points.back()[b].dominant_r;
    waves.insert(r);
    for (std::size_t i = 0; i < locus.k.size(); ++i) {
      ASSERT_EQ(locus.points[i][b].dominant_r, r) << "branch " << b << " at k = " << locus.k[i];
    }
  }
  EXPECT_EQ(waves.size(), static_cast<std::size_t>(r12::kBlades));  // every r once
  // And the tracked eigenvalue is the per-r problem's at every k.
  for (std::size_t i = 0; i < locus.k.size(); i += 3) {
    const EigenResult tuned = eigen_tuned(row, r12::aero().table(locus.k[i]));
    for (int b = 0; b < locus.branches; ++b) {
      const BranchPoint& p = locus.points[i][b];
      double best = INFINITY;
      for (const Eigenmode& m : tuned.modes) {
        if (m.dominant_r == p.dominant_r) best = std::min(best, std::abs(m.gamma - p.gamma));
      }
      EXPECT_LE(best, 1e-12) << "branch " << b;
    }
  }
  EXPECT_EQ(locus.ambiguous_steps, 0);
}

TEST(Tracking, DecoupledBladesStayOnTheirBlade) {
  // Five different blades, no interblade coupling: each mode lives on one blade.
  BladeProperties b;
  b.mu = 30.0;
  b.a = -0.2;
  b.x_alpha = 0.1;
  b.r_alpha = 0.5;
  b.omega_h = 0.5;
  BladeRow row = make_tuned_row(5, b, DofModel::Coupled);
  for (int s = 0; s < 5; ++s) {
    row.blades[s].omega_alpha = 1.0 + 0.03 * s;
    row.blades[s].omega_h = 0.5 + 0.12 * s;  // bending branches sweep past torsion ones
  }
  AeroCache aero(flutter_test::isolated_aero(5, b.a));
  RootLocusOptions o;
  o.k_min = 0.08;
  o.k_max = 3.0;
  o.k_points = 15;
  o.keep_modes = true;
  o.eigen = make_eigen_strategy(EigenBackend::DensePhysical);
  const RootLocus locus = compute_root_locus(row, aero, o);
  ASSERT_EQ(locus.branches, 10);
  for (int br = 0; br < locus.branches; ++br) {
    auto blade_of = [&](std::size_t i) {
      Eigen::Index s = 0;
      locus.modes[i][br].blades.rowwise().norm().maxCoeff(&s);
      return s;
    };
    const Eigen::Index s0 = blade_of(0);
    for (std::size_t i = 1; i < locus.k.size(); ++i) {
      ASSERT_EQ(blade_of(i), s0) << "branch " << br << " at k = " << locus.k[i];
    }
  }
}

struct GridCase {
  const char* name;
  MistuningKind kind;
  double level;
};

class GridIndependence : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridIndependence, CoarseAndFineLociAgreeAtCommonPoints) {
  MistuningSpec spec;
  spec.kind = GetParam().kind;
  spec.level = GetParam().level;
  spec.seed = 11;
  const BladeRow row = apply_mistuning(r12::row(DofModel::TorsionOnly), spec);
  const RootLocus coarse = compute_root_locus(row, r12::aero(), locus_options(9));
  const RootLocus fine = compute_root_locus(row, r12::aero(), locus_options(33));
  ASSERT_EQ(coarse.branches, fine.branches);
  // Compare at the coarse grid's own points (both loci also hold points inserted by step
  // halving, which differ); make_k_grid nests the 9-point grid in the 33-point one exactly.
  int compared = 0;
  for (double k : make_k_grid(0.3, 3.0, 9)) {
    const auto i =
        static_cast<std::size_t>(std::find(coarse.k.begin(), coarse.k.end(), k) - coarse.k.begin());
    const auto j =
        static_cast<std::size_t>(std::find(fine.k.begin(), fine.k.end(), k) - fine.k.begin());
    ASSERT_LT(i, coarse.k.size()) << "k = " << k << " not in the coarse locus";
    ASSERT_LT(j, fine.k.size()) << "k = " << k << " not in the fine locus";
    for (int b = 0; b < coarse.branches; ++b) {
      ASSERT_LE(std::abs(coarse.points[i][b].gamma - fine.points[j][b].gamma), 1e-13)
          << "branch " << b << " differs at k = " << k;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 9 * r12::kBlades);
  RecordProperty("coarse_points", static_cast<int>(coarse.k.size()));
  RecordProperty("fine_points", static_cast<int>(fine.k.size()));
}

INSTANTIATE_TEST_SUITE_P(
    Rotor12, GridIndependence,
    ::testing::Values(GridCase{"Alternating1p5", MistuningKind::Alternating, 0.015},
                      GridCase{"RandomSigma0p005", MistuningKind::RandomNormal, 0.005}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Tracking, AlternatingPairsStayPaired) {
  const BladeRow row = apply_deviations(r12::row(DofModel::TorsionOnly), BladeField::OmegaAlpha,
                                        alternating_deviations(r12::kBlades, 0.01));
  RootLocusOptions o = locus_options(10);
  o.keep_modes = true;
  const RootLocus locus = compute_root_locus(row, r12::aero(), o);
  const int half = r12::kBlades / 2;
  for (int b = 0; b < locus.branches; ++b) {
    const int pair = locus.points.back()[b].dominant_r % half;
    for (std::size_t i = 0; i < locus.k.size(); ++i) {
      const Eigen::VectorXd& w = locus.modes[i][b].wave_content;
      // Only r = pair and pair + N/2 are present, to the accuracy of a dense eigenvector
      // (eps ||P|| / gap: ~3e-9 where two eigenvalues of other pairs come close).
      const double others = std::sqrt(
          std::max(0.0, w.squaredNorm() - w(pair) * w(pair) - w(pair + half) * w(pair + half)));
      ASSERT_LE(others, 1e-6 * w.norm()) << "branch " << b << " at k = " << locus.k[i];
    }
  }
}

}  // namespace
}  // namespace bladerow
