#pragma once
// A Monte Carlo study (study.hpp) split over MPI ranks (issue 14: `mpirun -n P bladerow run
// study.toml`). Declared the same whether or not bladerow was built with MPI
// (BLADEROW_WITH_MPI, OpenMPI from Debian's libopenmpi-dev): without MPI, or in a process not
// started by mpirun / mpiexec, the session is rank 0 of 1 and run_study_mpi is run_study.
// MPI is a private dependency: no MPI header is reachable from here.
//
// Work split: the study's items (level_index, sample), flattened as
// item = level_index * samples + sample, go round-robin to the ranks (item % P == rank); each
// rank runs its items on StudyOptions::threads threads (0: the cores of its node divided by
// the ranks on that node, at least 1). Every rank prepares the study itself (the tables and the
// tuned peaks are deterministic, so the ranks' copies are the same bits). The records (and the
// kept blades) are gathered on rank 0 in item order, so rank 0's StudyResult equals
// run_study's on one process bit for bit (its `threads` is the root's, `ranks` is P); the other
// ranks return an empty result with root = false.
//
// Progress: StudyOptions::on_sample runs on rank 0 only, after each of its own samples and
// whenever another rank reports (every ~0.25 s); SampleProgress::done counts the samples of
// every rank known to rank 0 at that moment, `total` is the whole study.
//
// Failures: run_sample does not throw (a failed sample is its records' status). A rank whose
// preparation fails (e.g. a user table unreadable there) makes every rank return that status
// (one collective check after prepare_study, so no rank waits for another forever); an
// exception escaping a sample on some rank makes rank 0's result Failed with that message
// after the gather.
//
// Running as root: OpenMPI refuses unless OMPI_ALLOW_RUN_AS_ROOT=1 and
// OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 are set (the tests set them; docs/statistics.md).
#include "bladerow/statistics/study.hpp"

namespace bladerow {

/// MPI for the lifetime of the object (RAII): initialises MPI (MPI_THREAD_FUNNELED: only the
/// thread that made the session calls MPI) when bladerow was built with MPI and the process
/// was started by an MPI launcher (OpenMPI's OMPI_COMM_WORLD_SIZE or PMIx's PMIX_RANK in the
/// environment), and finalises it at destruction if it initialised it. Otherwise (no MPI, no
/// launcher, or MPI already initialised by the caller, which then also finalises it) it only
/// reports rank and size. One session per process at a time (a second one while the first is
/// alive throws std::logic_error). Not copyable.
class MpiSession {
 public:
  /// argc/argv may be null (MPI_Init accepts that); they are passed on to MPI unchanged.
  explicit MpiSession(int* argc = nullptr, char*** argv = nullptr);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }  ///< 0 .. size() - 1
  int size() const { return size_; }  ///< >= 1
  bool is_root() const { return rank_ == 0; }
  /// MPI is initialised and in use (false: rank 0 of 1 without MPI).
  bool active() const { return active_; }

  /// Built with MPI (BLADEROW_WITH_MPI found an MPI library).
  static bool built_with_mpi();
  /// The environment says an MPI launcher started this process.
  static bool launched_by_mpi();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool active_ = false;
  bool owns_ = false;  ///< this session called MPI_Init (and will call MPI_Finalize)
};

/// The study over the session's ranks (see the top of this file); collective: every rank must
/// call it, with the same spec (options.threads may differ; on_sample is used on rank 0 only).
/// Only the session's thread may call it (MPI_THREAD_FUNNELED). On one rank (or without MPI)
/// it is run_study(spec, options) with ranks = 1. Does not throw (statuses as run_study's).
StudyResult run_study_mpi(const MpiSession& session, const StudySpec& spec,
                          const StudyOptions& options = {});

}  // namespace bladerow
