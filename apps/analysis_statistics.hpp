#pragma once
// [statistics]: the app's Monte Carlo study (analysis_statistics.cpp), its tables
// (analysis_statistics_tables.cpp) and the library spec it runs.
//   samples.csv        level,sample,seed,quantity,R,k,value,blade,omega_ratio
//   statistics.csv     level,quantity,R,k,samples,failed,finite,mean,std,min,max,
//                      p5,p5_lower,p5_upper,p50,...,p99_upper,confidence,interval
//   sample_blades.csv  level,sample,blade,mu,r_alpha,x_alpha,a,omega_h,omega_alpha,zeta_h,
//                      zeta_alpha (keep_blades = true)
#include <functional>
#include <string>
#include <vector>

#include "bladerow/statistics/study.hpp"
#include "case.hpp"
#include "json_writer.hpp"

namespace bladerow {
class MpiSession;
}

namespace bladerow::cli {

/// The library's StudySpec of a run with [statistics]: the tuned row of the case, Whitehead's
/// aerodynamics with the case's [aero], the random model and levels, and the quantities
/// [response] (k, engine orders, band omega_min..omega_max with `points`, refine: the
/// resonances' points, wake_amplitude), [modes] (its one k) and [flutter] (its k range, the
/// façade's automatic search).
StudySpec study_spec(const RunSpec& run);

/// 5, 50, 95, 99 % (statistics.csv's pP columns).
const std::vector<double>& study_percentiles();

void write_samples_csv(const std::string& dir, const std::vector<SampleRecord>& records);
void write_statistics_csv(const std::string& dir, const std::vector<SampleRecord>& records,
                          double confidence);
void write_sample_blades_csv(const std::string& dir, const std::vector<SampleBlade>& blades);
void describe_statistics_tables(JsonWriter& j);

// Under mpirun (analysis_statistics_mpi.cpp, the library's statistics/study_mpi.hpp).
/// main()'s session (null: none).
void set_mpi_session(const MpiSession* session);
/// The session when the process is one of several MPI ranks, else null.
const MpiSession* mpi_session();
/// The study over the ranks (collective; the same spec and threads on every rank); rank 0's
/// result has every record, the other ranks' none. on_done(done, total): rank 0's progress.
/// Throws std::runtime_error when the study failed.
StudyResult run_study_on_ranks(const StudySpec& spec, int threads,
                               const std::function<void(std::size_t, std::size_t)>& on_done);

}  // namespace bladerow::cli
