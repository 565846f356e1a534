#pragma once
// A Monte Carlo mistuning study (issue 14's library core): `samples` random rows per level
// sigma, drawn from a random model (random_model.hpp) applied to a tuned blade row, each
// sample's quantities computed at fixed k (band_peak.hpp, least_stable_mode.hpp) and by the
// façade's flutter search (analysis.hpp: solve_flutter), results as SampleRecord rows
// (sample_record.hpp) ready for samples.csv, statistics by ensemble_statistics.hpp.
//
// Reproducibility: sample i of a study uses sample_seed(seed, i) only (counter_random.hpp),
// the same for every level (common random numbers); its computation does not depend on any
// other sample. Samples run on `threads` std::threads taking (level, sample) items from a
// shared counter; each result goes to its item's slot, so the records (in the order level,
// sample, then quantity: amplification per engine order as listed, mu_bar, localisation,
// flutter_speed) are the same bit for bit for any number of threads.
//
// The interface names are issue 14's [statistics] contract: samples, seed, levels,
// keep_blades; the quantities are the case's [response] (k, engine orders, band), [modes] (k)
// and [flutter] (the k range) analyses run on every sample.
#include <complex>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bladerow/aero_source.hpp"
#include "bladerow/analysis_options.hpp"
#include "bladerow/problem.hpp"
#include "bladerow/statistics/band_peak.hpp"
#include "bladerow/statistics/random_model.hpp"
#include "bladerow/statistics/row_spectrum.hpp"
#include "bladerow/statistics/sample_record.hpp"
#include "bladerow/structure/blade_row.hpp"

namespace bladerow {

/// [response]: the amplification per engine order at one k over one band.
struct StudyResponse {
  double k = 1.0;                            ///< > 0
  std::vector<int> engine_orders;            ///< each in [0, N), at least one, no repeats
  FrequencyBand band;                        ///< omega/omega0 band (uniform grid points)
  std::complex<double> wake_amplitude{1.0};  ///< w/V (cancels in the amplification)
  BandPeakOptions peak;
};

/// [modes]: the least stable mode at one k.
struct StudyModes {
  double k = 1.0;  ///< > 0
};

/// [flutter]: the flutter speed over a k range (the façade's search; method and options from
/// `options`, the range from `range`).
struct StudyFlutter {
  FlutterRange range;
  AnalysisOptions options;
};

struct StudySpec {
  BladeRow tuned;   ///< every blade equal (the case's tuned blade)
  AeroSource aero;  ///< Whitehead or user tables (read before the threads start)
  RandomModel model;
  std::vector<double> levels;  ///< sigma values, each finite and >= 0, at least one
  int samples = 1;             ///< >= 1
  std::uint64_t seed = 0;
  bool keep_blades = false;  ///< StudyResult::blades
  std::optional<StudyResponse> response;
  std::optional<StudyModes> modes;
  std::optional<StudyFlutter> flutter;
  /// Decomposition of the fixed-k quantities (row_spectrum.hpp), the same for every sample.
  SpectrumBackend backend = SpectrumBackend::Lapack;
  /// A subsonic source (AeroSource::subsonic, M > 0): with at least this many flutter searches
  /// (levels x samples) they all read one SubsonicInterpolant (aero/subsonic_source.hpp: split
  /// at the acoustic resonances, 1e-10 target, ~2e-12 measured against direct tables), built
  /// once and shared by the threads without a lock; below it, or 0, or when the interpolant
  /// does not converge, direct tables (one cache, serialised between threads). The build costs
  /// about as much as ~16 direct searches (Rotor 12, torsion, N = 56, M = 0.5, k 0.2..1.5:
  /// build 7.9 s, a search 0.076 s on it against 0.51 s on direct tables; docs/statistics.md).
  /// PreparedStudy::flutter_tables_path says which ran. Whitehead sources always read their
  /// interpolant.
  int subsonic_interpolant_min_searches = 32;
};

/// What the per-sample callback sees (after each finished sample, from the worker thread that
/// finished it; calls are serialised, never concurrent).
struct SampleProgress {
  std::size_t done = 0;   ///< samples finished so far (this one included)
  std::size_t total = 0;  ///< levels x samples
  int level_index = 0;
  int sample = 0;
  double seconds = 0.0;  ///< wall time since the study started
};

struct StudyOptions {
  int threads = 0;  ///< >= 0; 0: std::thread::hardware_concurrency() (at least 1)
  /// Optional; runs on a worker thread under the study's progress lock, so keep it short. It
  /// must not throw (an exception there ends the program, as from any std::thread).
  std::function<void(const SampleProgress&)> on_sample;
};

/// Everything the samples share, computed once (main thread): the fixed-k tables, the tuned
/// row's peaks (the amplification's denominators), the flutter tables' source.
struct PreparedStudy {
  StudySpec spec;
  AeroTable response_table;  ///< at response->k
  AeroTable modes_table;     ///< at modes->k
  /// The tables' aerodynamic matrices for the tuned row's N, DOF model and axis
  /// (row_spectrum.hpp): assembled once, used by every sample that fits them.
  PhysicalAero response_aero;
  PhysicalAero modes_aero;
  std::vector<BandPeak> tuned_peaks;  ///< one per response->engine_orders entry
  AeroTableFn flutter_tables;         ///< thread-safe k -> table (flutter only)
  /// AeroSource::breakpoints of the spec's source over the flutter range (M > 0: the acoustic
  /// resonances of every beta_r), the searches' grid breakpoints (flutter only).
  std::vector<double> flutter_breakpoints;
  /// Which tables the searches read: "whitehead-interpolant", "subsonic-interpolant",
  /// "direct" (subsonic or user tables; a sentence says why for a subsonic source), or empty
  /// without [flutter].
  std::string flutter_tables_path;
};

struct StudyResult : Summary {
  std::vector<SampleRecord> records;  ///< see the order above
  std::vector<SampleBlade> blades;    ///< keep_blades: level, sample, blade order
  std::vector<BandPeak> tuned_peaks;  ///< the tuned row's peak per engine order
  int threads = 1;                    ///< threads that ran (per rank under MPI)
  int ranks = 1;                      ///< MPI ranks that ran (run_study_mpi, study_mpi.hpp)
  std::string flutter_tables_path;    ///< PreparedStudy::flutter_tables_path (rank 0)
  bool root = true;  ///< false on the MPI ranks other than 0 (no records there: gathered on 0)
};

/// Validates the spec and computes the shared part (throws std::invalid_argument naming the
/// field; other exceptions of the tuned reference propagate).
PreparedStudy prepare_study(const StudySpec& spec);

/// Sample `sample` at level sigma alone: exactly what run_study records for it. Does not
/// throw: a failure is the records' status. `blades`, when given, receives the sample's row.
std::vector<SampleRecord> run_sample(const PreparedStudy& study, double level, int sample,
                                     std::vector<SampleBlade>* blades = nullptr);

/// The whole study (does not throw: an invalid spec is status InvalidInput, no records).
StudyResult run_study(const StudySpec& spec, const StudyOptions& options = {});

}  // namespace bladerow
