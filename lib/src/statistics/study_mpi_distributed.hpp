#pragma once
// The study over MPI_COMM_WORLD (study_mpi.hpp's protocol), for run_study_mpi with more than
// one rank. Without BLADEROW_HAVE_MPI it throws std::logic_error (never reached: an inactive
// session has one rank).
#include "bladerow/statistics/study.hpp"

namespace bladerow::detail {

StudyResult distributed_study(int rank, int ranks, const StudySpec& spec,
                              const StudyOptions& options);

}  // namespace bladerow::detail
