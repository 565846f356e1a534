// The study driver (statistics/study.hpp): every sample's records against direct single-row
// dense solves of the same blades (E-matrix peak search, eigen_e_matrix, the dense E-matrix
// flutter search on the same tables), sigma = 0 giving amplification exactly 1, 1 thread and
// 2 threads bit for bit, a sample run alone, the progress callback, kept blades and misuse.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/statistics/ensemble_statistics.hpp"
#include "study_rows.hpp"

namespace bladerow {
namespace {

using namespace stats_test;

constexpr int kBlades = kStudyBlades;

class StudyRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    StudyOptions o;
    o.threads = 1;
    one_ = new StudyResult(run_study(full_spec(), o));
  }
  static void TearDownTestSuite() {
    delete one_;
    one_ = nullptr;
  }
  static StudyResult* one_;
};
StudyResult* StudyRun::one_ = nullptr;

TEST_F(StudyRun, RecordsInTheStatedOrder) {
  ASSERT_EQ(one_->status, Status::Converged) << one_->message;
  // 2 levels x 3 samples x (2 amplifications, mu_bar, localisation, flutter_speed).
  ASSERT_EQ(one_->records.size(), 2u * 3u * 5u);
  const Quantity order[] = {Quantity::Amplification, Quantity::Amplification, Quantity::MuBar,
                            Quantity::Localisation, Quantity::FlutterSpeed};
  for (std::size_t i = 0; i < one_->records.size(); ++i) {
    const SampleRecord& r = one_->records[i];
    EXPECT_EQ(r.quantity, order[i % 5]);
    EXPECT_EQ(r.sample, static_cast<int>((i / 5) % 3));
    EXPECT_EQ(r.level, (i / 15) == 0 ? 0.0 : 0.01);
    EXPECT_EQ(r.seed, sample_seed(2026, static_cast<std::uint64_t>(r.sample)));
    EXPECT_EQ(r.status, Status::Converged) << r.message;
  }
  EXPECT_EQ(one_->tuned_peaks.size(), 2u);
}

TEST_F(StudyRun, TunedLevelGivesAmplificationExactlyOne) {
  for (const SampleRecord& r : one_->records) {
    if (r.level == 0.0 && r.quantity == Quantity::Amplification) {
      EXPECT_EQ(r.value, 1.0) << "R = " << r.R;
    }
  }
}

TEST_F(StudyRun, EverySampleEqualsTheDenseSingleRowSolves) {
  const StudySpec s = full_spec();
  const AeroTable response_table = direct_table(kBlades, 1.2);
  const AeroTable modes_table = direct_table(kBlades, 0.8);
  // The flutter reference reads the same interpolated tables as the study's searches.
  AeroCache flutter_tables(interpolated_whitehead_aero(rotor12_geometry(), kBlades, 0.0, 0.3, 1.6));
  const BladeRow tuned = s.tuned;
  std::map<int, ResponsePeak> tuned_peaks;
  double worst_amp = 0.0, worst_mu = 0.0, worst_ipr = 0.0, worst_speed = 0.0;
  for (const SampleRecord& r : one_->records) {
    const BladeRow row = sample_row(tuned, s.model, r.level, r.seed);
    if (r.quantity == Quantity::Amplification) {
      PeakSearchOptions o;
      o.grid_points = 2001;
      o.refined_candidates = 8;
      o.tolerance = 1e-13;
      const auto peak = [&](const BladeRow& b) {
        const AeroelasticSystem sys = assemble_system(b, response_table, Formulation::EMatrix);
        return find_response_peak(
            [&](double w) {
              return solve_response(sys, {r.R, 1.0}, w).blades;
            },
            0.95, 1.05, o);
      };
      if (tuned_peaks.count(r.R) == 0) tuned_peaks.emplace(r.R, peak(tuned));
      const ResponsePeak m = peak(row), t = tuned_peaks.at(r.R);
      worst_amp = std::max(worst_amp, std::abs(r.value / (m.amplitude / t.amplitude) - 1.0));
      if (r.level > 0.0) {
        EXPECT_EQ(r.blade, m.blade);  // (a tuned row's blades tie)
      }
      EXPECT_NEAR(r.omega_ratio, m.omega_ratio, 1e-5);
    } else if (r.quantity == Quantity::MuBar || r.quantity == Quantity::Localisation) {
      const EigenResult e = eigen_e_matrix(row, modes_table);
      if (r.quantity == Quantity::MuBar) {
        worst_mu = std::max(worst_mu, std::abs(r.value - e.least_stable().frequency.mu_bar));
      } else {
        const double ipr = 1.0 / inverse_participation_ratio(e.least_stable().blades);
        worst_ipr = std::max(worst_ipr, std::abs(r.value / ipr - 1.0));
      }
    } else {
      FlutterOptions o;
      o.locus.k_min = 0.3;
      o.locus.k_max = 1.6;
      o.locus.k_points = 12;
      o.mu_tolerance = 1e-13;
      o.locus.eigen = make_eigen_strategy(EigenBackend::DenseEMatrix);
      const FlutterSummary f = find_flutter(row, flutter_tables, o);
      ASSERT_EQ(f.status, FlutterStatus::Flutter) << f.BriefReport();
      worst_speed = std::max(worst_speed, std::abs(r.value / f.critical()->speed - 1.0));
      EXPECT_NEAR(r.k, f.critical()->k, 1e-9 * r.k);
    }
  }
  EXPECT_LT(worst_amp, 1e-10);
  EXPECT_LT(worst_mu, 1e-12);
  EXPECT_LT(worst_ipr, 1e-10);
  EXPECT_LT(worst_speed, 1e-10);
  std::printf(
      "[ study ] vs dense E-matrix: amplification %.1e, mu_bar %.1e (abs), 1/IPR %.1e, V_F %.1e "
      "(relative unless stated)\n",
      worst_amp, worst_mu, worst_ipr, worst_speed);
}

TEST_F(StudyRun, TwoThreadsGiveTheSameRecordsBitForBit) {
  StudyOptions o;
  o.threads = 2;
  const StudyResult two = run_study(full_spec(), o);
  EXPECT_EQ(two.threads, 2);
  expect_identical(one_->records, two.records);
}

TEST_F(StudyRun, ASampleRunAloneEqualsItsStudyRecords) {
  const PreparedStudy st = prepare_study(full_spec());
  const std::vector<SampleRecord> alone = run_sample(st, 0.01, 2);
  const std::vector<SampleRecord> in_study(one_->records.begin() + 25, one_->records.begin() + 30);
  expect_identical(alone, in_study);
}

TEST(Study, ProgressKeptBladesAndStatistics) {
  StudySpec s = rotor12_spec(kBlades, DofModel::TorsionOnly, 0.002);
  s.modes = StudyModes{1.0};
  s.samples = 5;
  s.keep_blades = true;
  std::vector<std::size_t> done;
  StudyOptions o;
  o.threads = 2;
  o.on_sample = [&](const SampleProgress& p) {
    EXPECT_EQ(p.total, 10u);
    done.push_back(p.done);
  };
  const StudyResult r = run_study(s, o);
  ASSERT_EQ(r.status, Status::Converged) << r.message;
  ASSERT_EQ(done.size(), 10u);
  for (std::size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i], i + 1);
  ASSERT_EQ(r.blades.size(), 2u * 5u * kBlades);
  for (const SampleBlade& b : r.blades) {
    const BladeRow row = sample_row(s.tuned, s.model, b.level, sample_seed(s.seed, b.sample));
    EXPECT_TRUE(row.blades[b.blade] == b.properties);
  }
  const std::vector<QuantityStatistics> st = summarize(r.records);
  ASSERT_EQ(st.size(), 4u);  // 2 levels x (mu_bar, localisation)
  EXPECT_EQ(st[0].quantity, Quantity::MuBar);
  EXPECT_EQ(st[0].samples, 5);
  EXPECT_EQ(st[0].std_dev, 0.0);  // sigma = 0: five tuned rows
  EXPECT_GT(st[2].std_dev, 0.0);
}

TEST(Study, AFailedSampleIsItsRecordsStatus) {
  // sigma = 3 on omega_alpha: most samples hold a blade with omega_alpha <= 0.
  StudySpec s = rotor12_spec(kBlades, DofModel::TorsionOnly, 0.0);
  s.modes = StudyModes{1.0};
  s.levels = {0.0, 3.0};
  s.samples = 4;
  const StudyResult r = run_study(s);
  ASSERT_EQ(r.status, Status::Converged) << r.message;
  ASSERT_EQ(r.records.size(), 16u);
  int failed = 0;
  for (const SampleRecord& rec : r.records) {
    if (rec.level == 0.0) {
      EXPECT_EQ(rec.status, Status::Converged);
    } else if (rec.status != Status::Converged) {
      ++failed;
      EXPECT_EQ(rec.status, Status::InvalidInput);
      EXPECT_TRUE(std::isnan(rec.value));
      EXPECT_NE(rec.message.find("omega_alpha"), std::string::npos) << rec.message;
    }
  }
  EXPECT_GT(failed, 0);
  const std::vector<QuantityStatistics> st = summarize(r.records);
  EXPECT_EQ(st[2].failed, failed / 2);
}

TEST(Study, InvalidSpecsAreAStatusNotAThrow) {
  StudySpec s = rotor12_spec(kBlades, DofModel::Coupled, 0.0);
  const auto message = [](const StudySpec& spec) {
    const StudyResult r = run_study(spec);
    EXPECT_EQ(r.status, Status::InvalidInput);
    EXPECT_TRUE(r.records.empty());
    return r.message;
  };
  EXPECT_NE(message(s).find("no quantity"), std::string::npos);
  s.modes = StudyModes{1.0};
  s.samples = 0;
  EXPECT_NE(message(s).find("samples"), std::string::npos);
  s.samples = 2;
  s.levels = {0.01, -1.0};
  EXPECT_NE(message(s).find("levels"), std::string::npos);
  s.levels = {0.01};
  s.response = StudyResponse{};
  s.response->engine_orders = {1, 1};
  EXPECT_NE(message(s).find("engine_orders"), std::string::npos);
  s.response->engine_orders = {kBlades};
  EXPECT_NE(message(s).find("engine_orders"), std::string::npos);
  s.response.reset();
  s.tuned = sample_row(s.tuned, s.model, 0.01, 1);
  EXPECT_NE(message(s).find("tuned"), std::string::npos);
}

// A subsonic study's searches on one SubsonicInterpolant (StudySpec::
// subsonic_interpolant_min_searches) against the same study on direct tables (the second
// method: every (k, beta_r) computed by subsonic_cascade_coefficients itself).
TEST(StudySubsonic, InterpolatedSearchesEqualTheDirectOnes) {
  StudySpec s = rotor12_spec(3, DofModel::Coupled, 0.0);
  s.aero = AeroSource::subsonic(rotor12_geometry(), 0.5);
  s.levels = {0.02};
  s.samples = 2;
  s.flutter = StudyFlutter{};
  s.flutter->range = FlutterRange{0.3, 1.6, 12};
  s.flutter->options.flutter.mu_tolerance = 1e-13;
  StudyOptions o;
  o.threads = 2;
  s.subsonic_interpolant_min_searches = 2;
  const StudyResult interpolated = run_study(s, o);
  s.subsonic_interpolant_min_searches = 0;
  const StudyResult direct = run_study(s, o);
  ASSERT_EQ(interpolated.status, Status::Converged) << interpolated.message;
  ASSERT_EQ(direct.status, Status::Converged) << direct.message;
  EXPECT_EQ(interpolated.flutter_tables_path, "subsonic-interpolant");
  EXPECT_EQ(direct.flutter_tables_path.rfind("direct (2 searches", 0), 0u)
      << direct.flutter_tables_path;
  ASSERT_EQ(interpolated.records.size(), 2u);
  ASSERT_EQ(direct.records.size(), 2u);
  int flutters = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const SampleRecord &a = interpolated.records[i], &b = direct.records[i];
    ASSERT_EQ(a.status, b.status) << a.message << " / " << b.message;
    ASSERT_EQ(std::isfinite(a.value), std::isfinite(b.value)) << a.value << " / " << b.value;
    if (!std::isfinite(a.value)) continue;  // no flutter in the range (inf) in both
    ++flutters;
    std::printf("[ study ] M = 0.5 sample %d: V_F %.12f (interpolated) %.12f (direct), k %.9f\n",
                a.sample, a.value, b.value, b.k);
    EXPECT_NEAR(a.value, b.value, 1e-9 * b.value);
    EXPECT_NEAR(a.k, b.k, 1e-8 * b.k);
  }
  EXPECT_GT(flutters, 0);  // the comparison must have a flutter point to compare
  s.subsonic_interpolant_min_searches = -1;
  EXPECT_EQ(run_study(s, o).status, Status::InvalidInput);
}

}  // namespace
}  // namespace bladerow
