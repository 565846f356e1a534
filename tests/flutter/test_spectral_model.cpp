// The block paths of the root locus and the flutter search (flutter/spectral_model.hpp: tuned
// per-r blocks, periodic rows in N/P blocks of P d) against the dense E-matrix reference of
// eq. (10)-(12): the same eigenvalues (as sets), modes that satisfy the dense physical
// equations, and flutter searches that return the same V_F and k_F.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/physical_system.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "flutter/spectral_model.hpp"
#include "flutter_rows.hpp"
#include "support/rotor12.hpp"

namespace bladerow {
namespace {

namespace r12 = test::rotor12;
using cd = std::complex<double>;

using flutter_test::make_row;
using flutter_test::name_of;
using flutter_test::Pattern;

AeroTable table_at(int n, double k) {
  AeroTable t;
  t.elastic_axis = 0.0;
  t.per_r = cascade_coefficients_all(r12::geometry(), k, n, 0.0);
  return t;
}

std::vector<cd> gammas(const EigenResult& r) {
  std::vector<cd> g;
  for (const Eigenmode& m : r.modes) g.push_back(m.gamma);
  return g;
}

/// max over the reference eigenvalues of the distance to the nearest unused one of `got`,
/// relative to max |gamma|; +inf when the counts differ.
double set_distance(const std::vector<cd>& reference, std::vector<cd> got) {
  if (reference.size() != got.size()) return INFINITY;
  double scale = 0.0;
  for (cd g : reference) scale = std::max(scale, std::abs(g));
  double worst = 0.0;
  for (cd g : reference) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < got.size(); ++j) {
      if (std::abs(got[j] - g) < std::abs(got[best] - g)) best = j;
    }
    worst = std::max(worst, std::abs(got[best] - g) / scale);
    got.erase(got.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return worst;
}

/// One row of the parameterised tests below (zeta: the structural damping of every mode).
struct RowCase {
  int blades;
  Pattern pattern;
  DofModel dof;
  double zeta = 0.002;
};

class BlockSpectrum : public ::testing::TestWithParam<RowCase> {};

TEST_P(BlockSpectrum, EqualsTheEMatrixEigenvaluesAndModesSolveThePhysicalSystem) {
  const RowCase c = GetParam();
  const BladeRow row = make_row(c.blades, c.pattern, c.dof, c.zeta);
  const AeroTable table = table_at(c.blades, 0.8);
  const EigenResult reference = eigen_e_matrix(row, table);
  const auto model = detail::make_spectral_model(row, make_eigen_strategy(EigenBackend::Automatic));
  const EigenResult blocks = detail::all_modes(*model, 0.8, table);
  const double dist = set_distance(gammas(reference), gammas(blocks));
  EXPECT_LE(dist, 1e-11) << model->path();

  // Every block mode solves (H - gamma I) x = 0 of the dense physical form (eq. 10').
  const PhysicalSystem system = assemble_physical(row, table);
  const int d = dofs_per_blade(c.dof);
  const double h_norm = system.H.norm();
  for (const Eigenmode& m : blocks.modes) {
    Eigen::VectorXcd x(c.blades * d);
    for (int s = 0; s < c.blades; ++s) {
      for (int j = 0; j < d; ++j) x(s * d + j) = m.blades(s, full_dof_index(c.dof, j));
    }
    const double residual = (system.H * x - m.gamma * x).norm() / (h_norm * x.norm());
    ASSERT_LE(residual, 1e-12) << model->path();
    EXPECT_NEAR(m.blades.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    // Waves: X = E Y (eq. 3), checked on blade 0 and the last blade.
    for (int s : {0, c.blades - 1}) {
      Eigen::RowVector2cd sum = Eigen::RowVector2cd::Zero();
      for (int r = 0; r < c.blades; ++r) sum += dft_phase(s, r, c.blades) * m.waves.row(r);
      EXPECT_LE((sum - m.blades.row(s)).norm(), 1e-12);
    }
  }
  const int period = detail::mistuning_period(row);
  EXPECT_EQ(model->groups(), period < c.blades ? c.blades / period : 1);
}

std::vector<RowCase> spectrum_cases() {
  std::vector<RowCase> out;
  for (DofModel dof : {DofModel::Coupled, DofModel::TorsionOnly, DofModel::BendingOnly}) {
    for (int n : {2, 3, 4, 6, 12}) {
      for (Pattern p : {Pattern::Tuned, Pattern::Alternating, Pattern::PeriodThree,
                        Pattern::AlternatingAxis, Pattern::Random}) {
        if ((p == Pattern::Alternating || p == Pattern::AlternatingAxis) && n % 2 != 0) continue;
        if (p == Pattern::PeriodThree && n % 3 != 0) continue;
        out.push_back({n, p, dof});
      }
    }
  }
  out.push_back({56, Pattern::Alternating, DofModel::Coupled});
  out.push_back({56, Pattern::AlternatingAxis, DofModel::Coupled});
  return out;
}

using flutter_test::critical_rank_at_k_max;
using flutter_test::dof_name;

INSTANTIATE_TEST_SUITE_P(Rows, BlockSpectrum, ::testing::ValuesIn(spectrum_cases()),
                         [](const ::testing::TestParamInfo<RowCase>& info) {
                           return "N" + std::to_string(info.param.blades) +
                                  name_of(info.param.pattern) + dof_name(info.param.dof);
                         });

TEST(BlockSpectrum, PeriodDetection) {
  EXPECT_EQ(detail::mistuning_period(make_row(12, Pattern::Tuned, DofModel::Coupled, 0.0)), 1);
  EXPECT_EQ(detail::mistuning_period(make_row(12, Pattern::Alternating, DofModel::Coupled, 0.0)),
            2);
  EXPECT_EQ(detail::mistuning_period(make_row(12, Pattern::PeriodThree, DofModel::Coupled, 0.0)),
            3);
  EXPECT_EQ(detail::mistuning_period(make_row(12, Pattern::Rogue, DofModel::Coupled, 0.0)), 12);
  // Forced paths that do not apply are misuse.
  const BladeRow rogue = make_row(12, Pattern::Rogue, DofModel::Coupled, 0.0);
  EXPECT_THROW(detail::make_spectral_model(rogue, make_eigen_strategy(EigenBackend::Periodic)),
               std::invalid_argument);
  EXPECT_THROW(detail::make_spectral_model(rogue, make_eigen_strategy(EigenBackend::Tuned)),
               std::invalid_argument);
}

// Flutter searches: Automatic (tuned / periodic / dense physical, tracked per block) against
// the dense E-matrix search tracking every branch of the row at once.
class AutomaticSearch : public ::testing::TestWithParam<RowCase> {};

TEST_P(AutomaticSearch, EqualsTheDenseEMatrixSearch) {
  const RowCase c = GetParam();
  const BladeRow row = make_row(c.blades, c.pattern, c.dof, c.zeta);
  AeroCache aero(r12::geometry(), c.blades, 0.0);
  FlutterOptions o;
  // The dense E-matrix reference costs O((N d)^3) per k: a narrower range for the largest row.
  const bool large = c.blades > 60;
  o.locus.k_min = large ? 0.8 : 0.3;
  o.locus.k_max = large ? 1.3 : 1.6;
  o.locus.k_points = large ? 4 : 10;
  o.mu_tolerance = 1e-13;
  o.locus.eigen = make_eigen_strategy(EigenBackend::DenseEMatrix);
  const FlutterSummary dense = find_flutter(row, aero, o);
  o.locus.eigen = make_eigen_strategy(EigenBackend::Automatic);
  const FlutterSummary fast = find_flutter(row, aero, o);
  ASSERT_EQ(fast.status, dense.status) << fast.FullReport() << dense.FullReport();
  EXPECT_EQ(dense.path, "dense-e-matrix");
  const int period = detail::mistuning_period(row);
  EXPECT_EQ(fast.path, period == 1 ? "tuned" : period < c.blades ? "periodic" : "dense-physical");
  ASSERT_TRUE(dense.critical() != nullptr || fast.critical() == nullptr);
  if (!dense.critical()) return;
  ASSERT_NE(fast.critical(), nullptr);
  EXPECT_NEAR(fast.critical()->speed / dense.critical()->speed, 1.0, 1e-8) << fast.FullReport();
  EXPECT_NEAR(fast.critical()->k / dense.critical()->k, 1.0, 1e-8);
  EXPECT_NEAR(fast.critical()->nu_bar / dense.critical()->nu_bar, 1.0, 1e-8);
  RecordProperty("V_F", std::to_string(fast.critical()->speed));
}

INSTANTIATE_TEST_SUITE_P(
    Rows, AutomaticSearch,
    ::testing::Values(RowCase{2, Pattern::Alternating, DofModel::Coupled, 0.0},
                      RowCase{3, Pattern::Random, DofModel::Coupled, 0.002},
                      RowCase{7, Pattern::Rogue, DofModel::TorsionOnly, 0.0},
                      RowCase{7, Pattern::Tuned, DofModel::Coupled, 0.002},
                      RowCase{12, Pattern::PeriodThree, DofModel::Coupled, 0.0},
                      RowCase{12, Pattern::AlternatingAxis, DofModel::TorsionOnly, 0.002},
                      RowCase{56, Pattern::Alternating, DofModel::TorsionOnly, 0.0},
                      RowCase{56, Pattern::Tuned, DofModel::TorsionOnly, 0.002},
                      RowCase{97, Pattern::Tuned, DofModel::TorsionOnly, 0.0}),
    [](const ::testing::TestParamInfo<RowCase>& info) {
      return "N" + std::to_string(info.param.blades) + name_of(info.param.pattern) +
             dof_name(info.param.dof) + (info.param.zeta > 0.0 ? "Damped" : "Undamped");
    });

// The least-stable subset path (shift-invert Arnoldi, the 10 least stable modes at every k)
// against the dense search of every branch: the same V_F, and never a silently different
// answer (an uncertified search says so). In the coupled row the critical branch ranks 34th
// of 64 at k_max, outside the 10 tracked at the start of the search: it must still be found.
TEST(LeastStableSearch, EqualsTheDenseSearchOrSaysUncertified) {
  for (DofModel dof : {DofModel::TorsionOnly, DofModel::Coupled}) {
    const BladeRow row = make_row(32, Pattern::Random, dof, 0.002);
    AeroCache aero(r12::geometry(), 32, 0.0);
    FlutterOptions o;
    o.locus.k_min = 0.3;
    o.locus.k_max = 1.6;
    o.locus.k_points = 12;
    o.mu_tolerance = 1e-13;
    o.refine_all = false;
    o.locus.eigen = make_eigen_strategy(EigenBackend::DensePhysical);
    o.keep_locus = true;
    const FlutterSummary dense = find_flutter(row, aero, o);
    o.keep_locus = false;
    ASSERT_TRUE(dense.critical() && dense.locus);
    // Where the critical branch ranks at k_max (the start of the search) among all N d modes:
    // beyond the 10 tracked there, it must be picked up later by the subset path.
    const int rank = critical_rank_at_k_max(dense);
    std::printf("[ LeastStable ] %s: the critical branch ranks %d of %zu at k_max\n",
                dof_name(dof).c_str(), rank + 1, dense.locus->points.back().size());
    if (dof == DofModel::Coupled) {
      EXPECT_GE(rank, 10);  // the constructed case: not among the tracked modes at first
    }
    o.locus.eigen = make_eigen_strategy(EigenBackend::LeastStable);
    const FlutterSummary subset = find_flutter(row, aero, o);
    EXPECT_FALSE(subset.all_branches);
    EXPECT_EQ(subset.path, "least-stable");
    ASSERT_EQ(dense.status, FlutterStatus::Flutter) << dense.FullReport();
    std::printf("[ LeastStable ] %s: dense V_F %.12f, subset %s\n", dof_name(dof).c_str(),
                dense.flutter_speed(), subset.BriefReport().c_str());
    if (!subset.certified) {
      EXPECT_NE(subset.BriefReport().find("UNCERTIFIED"), std::string::npos);
    }
    // For this row the critical branch is among the tracked ones (observed, not guaranteed
    // when uncertified: then the report says so).
    ASSERT_EQ(subset.status, FlutterStatus::Flutter) << subset.FullReport();
    EXPECT_NEAR(subset.flutter_speed() / dense.flutter_speed(), 1.0, 1e-8);
    EXPECT_NEAR(subset.critical()->k / dense.critical()->k, 1.0, 1e-8);
  }
}
// The critical search on the least-stable path (FrequencyFloorStop, critical_scan.hpp): the
// subset's locus stopped where the Bauer-Fike frequency floor excludes a slower crossing below,
// against the dense all-branch search over the whole range: the same V_F, k_F, and the stop
// taken above k_min (torsion-only: V_F ~ 2.18 and the floor nu_bar ~ 0.95 stop it near
// k = 0.32; the coupled floor is tested against the dense spectrum in tests/fast).
TEST(LeastStableSearch, CriticalStopEqualsTheDenseAllBranchSearch) {
  const BladeRow row = make_row(24, Pattern::Random, DofModel::TorsionOnly, 0.002);
  AeroCache aero(r12::geometry(), 24, 0.0);
  FlutterOptions o;
  o.locus.k_min = 0.05;
  o.locus.k_max = 0.8;
  o.locus.k_points = 10;
  o.mu_tolerance = 1e-13;
  o.refine_all = false;
  o.locus.eigen = make_eigen_strategy(EigenBackend::DensePhysical);
  o.search = FlutterSearchMode::AllBranches;
  const FlutterSummary dense = find_flutter(row, aero, o);
  ASSERT_EQ(dense.status, FlutterStatus::Flutter) << dense.FullReport();
  o.locus.eigen = make_eigen_strategy(EigenBackend::LeastStable);
  o.search = FlutterSearchMode::Critical;
  const FlutterSummary subset = find_flutter(row, aero, o);
  std::printf("[ LeastStable ] critical: dense V_F %.12f, subset %s, stop at k = %.4f\n",
              dense.flutter_speed(), subset.BriefReport().c_str(), subset.scan_stop_k);
  EXPECT_EQ(subset.path, "least-stable");
  EXPECT_EQ(subset.search, "critical");
  ASSERT_EQ(subset.status, FlutterStatus::Flutter) << subset.FullReport();
  EXPECT_NEAR(subset.flutter_speed() / dense.flutter_speed(), 1.0, 1e-8);
  EXPECT_NEAR(subset.critical()->k / dense.critical()->k, 1.0, 1e-8);
  EXPECT_GT(subset.scan_stop_k, o.locus.k_min);  // the stop was taken
  if (!subset.certified) {
    EXPECT_NE(subset.BriefReport().find("UNCERTIFIED"), std::string::npos);
  }
}
}  // namespace
}  // namespace bladerow
