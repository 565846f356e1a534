// MpiSession and run_study_mpi (statistics/study_mpi.hpp). The MPI calls are compiled only
// with BLADEROW_HAVE_MPI (lib/CMakeLists.txt, BLADEROW_WITH_MPI); the distributed study itself
// is in study_mpi_distributed.cpp.
#include "bladerow/statistics/study_mpi.hpp"

#include <atomic>
#include <cstdlib>
#include <stdexcept>

#include "statistics/study_mpi_distributed.hpp"

#ifdef BLADEROW_HAVE_MPI
// The C API only (OpenMPI / MPICH would otherwise pull in the deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace bladerow {

namespace {

std::atomic<bool> session_alive{false};

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0';
}

}  // namespace

bool MpiSession::built_with_mpi() {
#ifdef BLADEROW_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool MpiSession::launched_by_mpi() {
  // OpenMPI's mpirun / mpiexec (OMPI_*), a PMIx launcher (PRRTE, Slurm's srun --mpi=pmix),
  // MPICH's Hydra and PMI-1 launchers (PMI_RANK).
  return env_set("OMPI_COMM_WORLD_SIZE") || env_set("PMIX_RANK") || env_set("PMI_RANK");
}

MpiSession::MpiSession([[maybe_unused]] int* argc, [[maybe_unused]] char*** argv) {
  if (session_alive.exchange(true)) {
    throw std::logic_error("MpiSession: one session per process (another one is alive)");
  }
#ifdef BLADEROW_HAVE_MPI
  int initialized = 0;
  int finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (!initialized && !finalized && launched_by_mpi()) {
    int provided = 0;
    // MPI's default error handler aborts the job on failure (no return to report).
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    owns_ = true;
    initialized = 1;
  }
  if (initialized && !finalized) {
    active_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
#endif
}

MpiSession::~MpiSession() {
#ifdef BLADEROW_HAVE_MPI
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (owns_ && !finalized) MPI_Finalize();
#endif
  session_alive = false;
}

StudyResult run_study_mpi(const MpiSession& session, const StudySpec& spec,
                          const StudyOptions& options) {
  if (!session.active() || session.size() <= 1) return run_study(spec, options);
  return detail::distributed_study(session.rank(), session.size(), spec, options);
}

}  // namespace bladerow
