// `mpirun -n 2 bladerow run` of a [statistics] study (issue 14): the tables equal one process's
// byte for byte, one stdout line (rank 0's), no partial folder left. Skipped when bladerow was
// built without MPI or no mpirun is on PATH. OpenMPI as root needs its allow-run-as-root
// variables; leak detection is off for the spawned ranks (OpenMPI's own allocations live to exit).
#include <gtest/gtest.h>

#include <string>

#include "bladerow/statistics/study_mpi.hpp"
#include "cli_cases.hpp"
#include "cli_process.hpp"

namespace {

using namespace bladerow::clitest;

TEST(CliStatisticsMpi, TwoRanksWriteWhatOneProcessWrites) {
  if (!bladerow::MpiSession::built_with_mpi() || std::system("command -v mpirun >/dev/null") != 0)
    GTEST_SKIP() << "no MPI";
  const std::string dir = scratch_dir("stats_mpi");
  write_file(dir + "/case.toml",
             small_row(6, "zeta_h = 0.004\nzeta_alpha = 0.004\n") +
                 "\n[mistuning]\nkind = \"random-normal\"\nproperty = \"omega_alpha\"\nlevel = "
                 "0.02\n\n[response]\nk = 0.8\nengine_orders = [1, 2]\nomega_min = 0.9\nomega_max "
                 "= 1.1\npoints = 41\n\n[modes]\nk = 0.5\n\n[statistics]\nsamples = 7\nseed = "
                 "4\nlevels = [0.01, 0.03]\nkeep_blades = true\n");
  const Result one = run_cli({"run", dir + "/case.toml", "-o", dir + "/one", "-q"});
  ASSERT_EQ(one.status, 0) << one.err;
  const std::string cmd =
      "cd " + quoted(dir) +
      " && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=detect_leaks=0 "
      "timeout 120 mpirun -n 2 --oversubscribe " +
      quoted(BLADEROW_CLI_PATH) + " run case.toml -o two -q --threads 1 >mpi.out 2>mpi.err";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << slurp(dir + "/mpi.err");
  for (const char* t : {"samples.csv", "statistics.csv", "sample_blades.csv", "blades.csv"})
    EXPECT_EQ(slurp(dir + "/two/" + t), slurp(dir + "/one/" + t)) << t;
  const std::string out = slurp(dir + "/mpi.out");
  EXPECT_EQ(out.find("bladerow run:"), out.rfind("bladerow run:")) << out;  // rank 0 only
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".two.partial"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
