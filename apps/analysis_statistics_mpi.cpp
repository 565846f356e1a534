// [statistics] under mpirun (issue 14; lib statistics/study_mpi.hpp): the process's MPI session
// (made by main()), the study split over the ranks with run_study_mpi (rank 0 gathers every
// record, the same bits as one process), and the ranks other than 0, which compute their share
// of the samples and write nothing (no folder, no stdout line). Under MPI a study is not
// checkpointed (--resume is refused) and SIGINT/SIGTERM take effect after the study.
#include <stdexcept>

#include "analysis_statistics.hpp"
#include "bladerow/statistics/study_mpi.hpp"

namespace bladerow::cli {
namespace {

const MpiSession* g_session = nullptr;

}  // namespace

void set_mpi_session(const MpiSession* session) {
  g_session = session;
}

const MpiSession* mpi_session() {
  return g_session != nullptr && g_session->size() > 1 ? g_session : nullptr;
}

StudyResult run_study_on_ranks(const StudySpec& spec, int threads,
                               const std::function<void(std::size_t, std::size_t)>& on_done) {
  StudyOptions o;
  o.threads = threads;
  if (on_done) o.on_sample = [&](const SampleProgress& p) { on_done(p.done, p.total); };
  StudyResult r = run_study_mpi(*mpi_session(), spec, o);
  if (r.root && !r.IsSolutionUsable())
    throw std::runtime_error("the study on " + std::to_string(mpi_session()->size()) +
                             " ranks failed: " + r.message);
  return r;
}

}  // namespace bladerow::cli
