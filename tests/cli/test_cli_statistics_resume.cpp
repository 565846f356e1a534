// `bladerow run --resume` of a [statistics] study (issue 14): a run interrupted by SIGTERM
// exits 130 with no result folder and its finished samples in the checkpoint; a second run
// without --resume is refused (the checkpoint kept); `--resume` computes the rest, and the
// result folder's tables equal an uninterrupted run's byte for byte; a torn last line (a
// kill -9 in the middle of a write) is dropped; a checkpoint of another case is refused and
// left as it is.
#include <gtest/gtest.h>

#include <string>

#include "cli_cases.hpp"
#include "cli_process.hpp"

namespace {

using namespace bladerow::clitest;

const std::string kCase = small_row(6, "zeta_h = 0.004\nzeta_alpha = 0.004\n") +
                          "\n[mistuning]\nkind = \"random-normal\"\nproperty = "
                          "\"omega_alpha\"\nlevel = 0.02\n\n[response]\nk = 0.8\nengine_orders "
                          "= [1]\nomega_min = 0.9\nomega_max = 1.1\npoints = 41\n\n[modes]\nk = "
                          "0.5\n\n[statistics]\nsamples = 1500\nseed = 3\nlevels = [0.01, 0.02]\n"
                          "keep_blades = true\n";

int shell(const std::string& cmd) {
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

const char* const kTables[] = {"samples.csv", "statistics.csv", "sample_blades.csv", "blades.csv"};

TEST(CliStatisticsResume, InterruptedThenResumedEqualsUninterrupted) {
  const std::string dir = scratch_dir("stats_resume");
  write_file(dir + "/case.toml", kCase);
  const Result whole = run_cli({"run", dir + "/case.toml", "-o", dir + "/whole", "-q"});
  ASSERT_EQ(whole.status, 0) << whole.err;

  // SIGTERM once the checkpoint holds a few samples (header + 3 lines).
  const std::string checkpoint = dir + "/.out.statistics-checkpoint";
  const std::string cmd =
      "cd " + quoted(dir) + "; " + quoted(BLADEROW_CLI_PATH) +
      " run case.toml -o out -q --threads 1 2>run.err & p=$!; "
      "until [ \"$(wc -l < .out.statistics-checkpoint 2>/dev/null || echo 0)\""
      " -ge 4 ] || ! kill -0 $p 2>/dev/null; do sleep 0.01; done; kill -TERM $p; "
      "wait $p; echo $? > run.status";
  ASSERT_EQ(shell("sh -c " + quoted(cmd)), 0);
  ASSERT_EQ(slurp(dir + "/run.status"), "130\n") << slurp(dir + "/run.err");
  EXPECT_NE(slurp(dir + "/run.err").find("continue with --resume"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/out"));
  ASSERT_TRUE(fs::exists(checkpoint));
  // A line torn by a kill -9 in the middle of a write: dropped on resume.
  { std::ofstream(checkpoint, std::ios::app) << ".\t1\t7\t3\t0\t1\tnan"; }
  const std::string kept = slurp(checkpoint);

  const Result again = run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q"});
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(checkpoint), kept);

  const Result resumed =
      run_cli({"run", dir + "/case.toml", "-o", dir + "/out", "-q", "--resume", "--threads", "2"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  for (const char* t : kTables)
    EXPECT_EQ(slurp(dir + "/out/" + t), slurp(dir + "/whole/" + t)) << t;
  EXPECT_FALSE(fs::exists(checkpoint));  // removed once the result is in place
  const std::string json = slurp(dir + "/out/results.json");
  EXPECT_EQ(json.find("\"samples_resumed\": 0"), std::string::npos) << "nothing was resumed";
  fs::remove_all(dir);
}

TEST(CliStatisticsResume, CheckpointOfAnotherCaseIsRefusedAndKept) {
  const std::string dir = scratch_dir("stats_other");
  write_file(dir + "/case.toml", kCase);
  const std::string checkpoint = dir + "/.out.statistics-checkpoint";
  const std::string foreign = "bladerow-statistics-checkpoint 1 0123456789abcdef\n";
  write_file(checkpoint, foreign);
  for (const bool resume : {false, true}) {
    std::vector<std::string> args = {"run", dir + "/case.toml", "-o", dir + "/out", "-q"};
    if (resume) args.push_back("--resume");
    const Result r = run_cli(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("another case"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(checkpoint), foreign);
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
  // --resume and --threads only apply to a study.
  write_file(dir + "/plain.toml", small_row(6) + "\n[modes]\nk = 0.5\n");
  const Result plain = run_cli({"run", dir + "/plain.toml", "-o", dir + "/p", "-q", "--resume"});
  EXPECT_EQ(plain.status, 2);
  EXPECT_NE(plain.err.find("[statistics]"), std::string::npos) << plain.err;
  fs::remove_all(dir);
}

}  // namespace
