// run_study_mpi (statistics/study_mpi.hpp) and its byte transport. Registered twice
// (tests/statistics/CMakeLists.txt): as plain tests (no launcher: rank 0 of 1, so run_study_mpi
// is run_study), and, when bladerow is built with MPI, the whole binary under
// `mpirun --oversubscribe -np 2` (ctest statistics_mpi_2ranks), where rank 0 checks that the
// records and blades gathered from both ranks equal run_study's in one process bit for bit, and
// rank 1 that it got an empty non-root result. main() holds the process's MpiSession.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "bladerow/statistics/study_mpi.hpp"
#include "statistics/study_transport.hpp"
#include "study_rows.hpp"

namespace bladerow {
namespace {

using namespace stats_test;

MpiSession* session = nullptr;

/// full_spec with 5 samples per level (10 items: on 3 ranks 4/3/3) and the blades kept;
/// threads 1 and 2 alternate with the rank. Without the flutter search, to keep the sanitizer
/// run short (LSan unwinds every allocation's stack slowly there, CMakeLists.txt): its records
/// are plain SampleRecords like the others (the transport test covers +inf and NaN values).
StudySpec mpi_spec() {
  StudySpec s = full_spec();
  s.flutter.reset();
  s.samples = 5;
  s.keep_blades = true;
  return s;
}

void expect_same_blades(const std::vector<SampleBlade>& a, const std::vector<SampleBlade>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same_bits(a[i].level, b[i].level));
    EXPECT_EQ(a[i].sample, b[i].sample);
    EXPECT_EQ(a[i].blade, b[i].blade);
    EXPECT_TRUE(a[i].properties == b[i].properties) << i;
  }
}

TEST(StudyMpi, RankZeroEqualsOneProcessBitForBit) {
  const StudySpec spec = mpi_spec();
  StudyOptions o;
  o.threads = 1 + session->rank() % 2;
  std::vector<SampleProgress> seen;
  o.on_sample = [&](const SampleProgress& p) { seen.push_back(p); };
  const StudyResult r = run_study_mpi(*session, spec, o);
  ASSERT_EQ(r.status, Status::Converged) << r.message;
  EXPECT_EQ(r.ranks, session->size());
  if (!session->is_root()) {
    EXPECT_FALSE(r.root);
    EXPECT_TRUE(r.records.empty());
    EXPECT_TRUE(r.blades.empty());
    EXPECT_TRUE(seen.empty());  // progress on rank 0 only
    return;
  }
  EXPECT_TRUE(r.root);
  std::printf("[ mpi ] %s\n", r.message.c_str());
  StudyOptions one;
  one.threads = 1;
  const StudyResult ref = run_study(spec, one);
  ASSERT_EQ(ref.status, Status::Converged) << ref.message;
  ASSERT_EQ(r.records.size(), 2u * 5u * 4u);
  expect_identical(r.records, ref.records);
  expect_same_blades(r.blades, ref.blades);
  ASSERT_EQ(r.tuned_peaks.size(), ref.tuned_peaks.size());
  for (std::size_t i = 0; i < r.tuned_peaks.size(); ++i) {
    EXPECT_TRUE(same_bits(r.tuned_peaks[i].amplitude, ref.tuned_peaks[i].amplitude));
  }
  // Progress: non-decreasing, ending at every rank's samples.
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].total, 10u);
    if (i > 0) {
      EXPECT_GE(seen[i].done, seen[i - 1].done);
    }
  }
  EXPECT_EQ(seen.back().done, 10u);
}

TEST(StudyMpi, InvalidSpecIsAStatusOnEveryRank) {
  StudySpec spec = mpi_spec();
  spec.samples = 0;
  const StudyResult r = run_study_mpi(*session, spec);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_NE(r.message.find("samples"), std::string::npos) << r.message;
  EXPECT_TRUE(r.records.empty());
}

TEST(StudyMpi, MoreRanksThanSamples) {
  StudySpec spec = mpi_spec();
  spec.levels = {0.01};
  spec.samples = 1;
  const StudyResult r = run_study_mpi(*session, spec);
  ASSERT_EQ(r.status, Status::Converged) << r.message;
  if (session->is_root()) {
    expect_identical(r.records, run_study(spec).records);
  }
}

TEST(MpiSession, WithoutALauncherRankZeroOfOne) {
  if (MpiSession::launched_by_mpi()) GTEST_SKIP() << "started by an MPI launcher";
  EXPECT_EQ(session->rank(), 0);
  EXPECT_EQ(session->size(), 1);
  EXPECT_TRUE(session->is_root());
  EXPECT_FALSE(session->active());
}

TEST(MpiSession, OnePerProcess) {
  EXPECT_THROW(MpiSession second, std::logic_error);
}

TEST(StudyTransport, RoundTripKeepsEveryBit) {
  detail::RankPayload p;
  p.status = Status::Failed;
  p.message = "rank message";
  detail::ItemOutput o;
  SampleRecord rec;
  rec.level = 0.01;
  rec.sample = 6;
  rec.seed = 0xfedcba9876543210ull;
  rec.quantity = Quantity::FlutterSpeed;
  rec.R = -1;
  rec.k = std::numeric_limits<double>::quiet_NaN();
  rec.value = std::numeric_limits<double>::infinity();
  rec.blade = 3;
  rec.omega_ratio = -0.0;
  rec.status = Status::NotConverged;
  rec.message = "not converged";
  o.records = {rec, SampleRecord{}};
  SampleBlade b;
  b.level = 0.01;
  b.sample = 6;
  b.blade = 2;
  b.properties.omega_alpha = 1.0 + 1e-15;
  b.properties.zeta_alpha = 5e-324;  // subnormal
  o.blades = {b};
  p.outputs = {o, detail::ItemOutput{}};
  const std::vector<char> bytes = detail::pack_payload(p);
  const detail::RankPayload q = detail::unpack_payload(bytes);
  EXPECT_EQ(q.status, p.status);
  EXPECT_EQ(q.message, p.message);
  ASSERT_EQ(q.outputs.size(), 2u);
  expect_identical(q.outputs[0].records, p.outputs[0].records);
  EXPECT_EQ(q.outputs[0].records[0].message, "not converged");
  expect_same_blades(q.outputs[0].blades, p.outputs[0].blades);
  EXPECT_TRUE(q.outputs[1].records.empty());
  // Truncated or extended bytes are an error, not a short result.
  for (const std::size_t cut :
       {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(detail::unpack_payload(std::vector<char>(bytes.begin(), bytes.begin() + cut)),
                 std::runtime_error)
        << cut;
  }
  std::vector<char> longer = bytes;
  longer.push_back(0);
  EXPECT_THROW(detail::unpack_payload(longer), std::runtime_error);
}

}  // namespace
}  // namespace bladerow

int main(int argc, char** argv) {
  // MPI first (it may consume its own arguments), then GoogleTest.
  bladerow::MpiSession mpi(&argc, &argv);
  bladerow::session = &mpi;
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
