// The Monte Carlo study driver (statistics/study.hpp).
#include "bladerow/statistics/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/aero/subsonic_source.hpp"
#include "bladerow/analysis.hpp"
#include "bladerow/flutter/aero_cache.hpp"
#include "bladerow/statistics/counter_random.hpp"
#include "bladerow/statistics/least_stable_mode.hpp"
#include "facade/checks.hpp"
#include "statistics/study_runner.hpp"
#include "structure/validation.hpp"

namespace bladerow {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void validate_spec(const StudySpec& s) {
  s.tuned.validate();
  if (!is_tuned(s.tuned)) {
    throw std::invalid_argument("StudySpec: tuned must be a tuned row (every blade equal)");
  }
  if (s.aero.empty()) throw std::invalid_argument("StudySpec: aero is empty (no source)");
  s.model.validate();
  if (s.levels.empty()) throw std::invalid_argument("StudySpec: levels must not be empty");
  for (const double l : s.levels) detail::require_non_negative("StudySpec: ", "levels[]", l);
  if (s.samples < 1) {
    throw std::invalid_argument("StudySpec: samples must be >= 1 (got " +
                                std::to_string(s.samples) + ")");
  }
  if (!s.response && !s.modes && !s.flutter) {
    throw std::invalid_argument("StudySpec: no quantity (response, modes or flutter)");
  }
  if (s.response) {
    detail::require_positive("StudySpec: ", "response.k", s.response->k);
    if (s.response->engine_orders.empty()) {
      throw std::invalid_argument("StudySpec: response.engine_orders must not be empty");
    }
    std::set<int> seen;
    for (const int r : s.response->engine_orders) {
      if (r < 0 || r >= s.tuned.size() || !seen.insert(r).second) {
        throw std::invalid_argument("StudySpec: response.engine_orders must be distinct, in [0, " +
                                    std::to_string(s.tuned.size()) + ") (got " + std::to_string(r) +
                                    ")");
      }
    }
    detail::require(detail::band_error(s.response->band));
    s.response->peak.validate();
  }
  if (s.modes) detail::require_positive("StudySpec: ", "modes.k", s.modes->k);
  if (s.subsonic_interpolant_min_searches < 0) {
    throw std::invalid_argument("StudySpec: subsonic_interpolant_min_searches must be >= 0 (got " +
                                std::to_string(s.subsonic_interpolant_min_searches) + ")");
  }
  if (s.flutter) detail::require(detail::k_range_error(s.flutter->range));
}

/// The subsonic interpolant for every sample's search, or null with `why` (direct tables):
/// fewer searches than spec.subsonic_interpolant_min_searches, or no convergence. Its
/// evaluation budget grows with the pieces (one per beta_r and resonance in the range, ~36-108
/// nodes each) so that large rows can converge.
std::shared_ptr<const SubsonicInterpolant> subsonic_interpolant(const StudySpec& spec,
                                                                std::string& why) {
  const FlutterRange& r = spec.flutter->range;
  const int n = spec.tuned.size();
  const std::size_t searches = spec.levels.size() * static_cast<std::size_t>(spec.samples);
  const int min_searches = spec.subsonic_interpolant_min_searches;
  if (min_searches <= 0 || searches < static_cast<std::size_t>(min_searches)) {
    why = std::to_string(searches) + " searches; the subsonic interpolant from " +
          std::to_string(min_searches);
    return nullptr;
  }
  const CascadeGeometry g = *spec.aero.geometry();
  const double mach = *spec.aero.mach();
  long pieces = 0;
  for (int i = 0; i < n; ++i) {
    pieces += 1 + static_cast<long>(
                      resonant_frequencies(g, 2.0 * M_PI * i / n, mach, r.k_min, r.k_max).size());
  }
  SubsonicOptions so;
  so.terms = spec.aero.options().terms;
  SubsonicInterpolantOptions io;
  io.max_evaluations =
      static_cast<int>(std::min<long>(std::max<long>(io.max_evaluations, 120 * pieces), 1L << 30));
  auto f = std::make_shared<const SubsonicInterpolant>(g, n, spec.tuned.blades.front().a, mach,
                                                       r.k_min, r.k_max, so, io);
  if (f->converged()) return f;
  why = "the subsonic interpolant did not converge (error estimate " +
        std::to_string(f->error_estimate()) + ")";
  return nullptr;
}

/// A thread-safe table source for the flutter searches of the samples; `path` says which.
AeroTableFn flutter_source(StudySpec& spec, std::string& path) {
  const FlutterRange& r = spec.flutter->range;
  const int n = spec.tuned.size();
  const double axis = spec.tuned.blades.front().a;
  const std::optional<CascadeGeometry> g = spec.aero.geometry();
  if (g && spec.aero.name() == "whitehead") {
    // The façade's interpolant (AeroSource::flutter_tables builds the same one); its
    // evaluation is const, so the samples share it without a lock.
    path = "whitehead-interpolant";
    return interpolated_whitehead_aero(*g, n, axis, r.k_min, r.k_max);
  }
  path = "direct";
  if (g && spec.aero.name() == "subsonic" && spec.aero.mach().value_or(0.0) > 0.0) {
    std::string why;
    if (auto f = subsonic_interpolant(spec, why)) {
      path = "subsonic-interpolant";
      return [f](double k) { return f->table(k); };
    }
    path += " (" + why + ")";
  }
  AeroCache* cache = &spec.aero.flutter_tables(n, axis, r.k_min, r.k_max);
  auto mutex = std::make_shared<std::mutex>();
  return [cache, mutex](double k) {
    const std::lock_guard<std::mutex> lock(*mutex);
    return cache->table(k);
  };
}

SampleRecord base_record(double level, int sample, std::uint64_t seed, Quantity q) {
  SampleRecord r;
  r.level = level;
  r.sample = sample;
  r.seed = seed;
  r.quantity = q;
  r.k = kNaN;
  r.value = kNaN;
  r.omega_ratio = kNaN;
  return r;
}

/// Runs body under the façade's exception table; on failure the records out[first, last) get
/// the status and message, and NaN values.
template <class Body>
void guarded_records(std::vector<SampleRecord>& out, std::size_t first, std::size_t last,
                     Body&& body) {
  Summary s;
  detail::guarded(s, [&] {
    body();
    s.status = Status::Converged;
  });
  if (s.status == Status::Converged) return;
  for (std::size_t i = first; i < last; ++i) {
    out[i].value = kNaN;
    out[i].status = s.status;
    out[i].message = s.message;
  }
}

/// Every record of one sample, values NaN, in the order of study.hpp.
std::vector<SampleRecord> blank_records(const StudySpec& spec, double level, int sample,
                                        std::uint64_t seed) {
  std::vector<SampleRecord> out;
  if (spec.response) {
    for (const int R : spec.response->engine_orders) {
      out.push_back(base_record(level, sample, seed, Quantity::Amplification));
      out.back().R = R;
      out.back().k = spec.response->k;
    }
  }
  if (spec.modes) {
    for (const Quantity q : {Quantity::MuBar, Quantity::Localisation}) {
      out.push_back(base_record(level, sample, seed, q));
      out.back().k = spec.modes->k;
    }
  }
  if (spec.flutter) out.push_back(base_record(level, sample, seed, Quantity::FlutterSpeed));
  return out;
}

/// Fills out[first ..] (one record per engine order).
void response_records(const PreparedStudy& st, const BladeRow& row, std::vector<SampleRecord>& out,
                      std::size_t first) {
  const StudyResponse& r = *st.spec.response;
  guarded_records(out, first, first + r.engine_orders.size(), [&] {
    const RowSpectrum sp =
        row_spectrum(row, st.response_table, st.response_aero, st.spec.backend, true);
    for (std::size_t i = 0; i < r.engine_orders.size(); ++i) {
      const BandPeak p = band_peak(sp, {r.engine_orders[i], r.wake_amplitude}, r.band, r.peak);
      SampleRecord& rec = out[first + i];
      rec.value = p.amplitude / st.tuned_peaks[i].amplitude;
      rec.blade = p.blade;
      rec.omega_ratio = p.omega_ratio;
    }
  });
}

/// Fills out[first] (mu_bar) and out[first + 1] (localisation).
void modes_records(const PreparedStudy& st, const BladeRow& row, std::vector<SampleRecord>& out,
                   std::size_t first) {
  guarded_records(out, first, first + 2, [&] {
    const RowSpectrum sp = row_spectrum(row, st.modes_table, st.modes_aero, st.spec.backend, false);
    const LeastStableMode m = least_stable_mode(sp);
    out[first].value = m.frequency.mu_bar;
    out[first + 1].value = m.inverse_ipr;
  });
}

/// Fills rec (the façade does not throw: its status is the record's).
void flutter_record(const PreparedStudy& st, const BladeRow& row, SampleRecord& rec) {
  Problem p(row, AeroSource::tables(st.flutter_tables, "study tables", st.flutter_breakpoints));
  p.k_range = st.spec.flutter->range;
  // Only the flutter point is recorded: the critical search (flutter_search.hpp,
  // FlutterSearchMode) unless the study's options ask for another one.
  AnalysisOptions options = st.spec.flutter->options;
  if (options.flutter.search == FlutterSearchMode::Automatic) {
    options.flutter.search = FlutterSearchMode::Critical;
  }
  const FlutterResult f = solve_flutter(p, options);
  rec.status = f.status;
  if (!f.IsSolutionUsable()) {
    rec.message = f.message;
    return;
  }
  if (const FlutterCrossing* c = f.critical()) {
    rec.k = c->k;
    rec.value = c->speed;
  } else {
    rec.value = f.outcome() == FlutterStatus::StableOverRange ? kInf : 0.0;
  }
}

}  // namespace

std::string ToString(Quantity quantity) {
  switch (quantity) {
    case Quantity::Amplification:
      return "amplification";
    case Quantity::MuBar:
      return "mu_bar";
    case Quantity::Localisation:
      return "localisation";
    case Quantity::FlutterSpeed:
      return "flutter_speed";
  }
  throw std::invalid_argument("Quantity: unknown enumerator");
}

Quantity QuantityFromString(const std::string& name) {
  for (const Quantity q :
       {Quantity::Amplification, Quantity::MuBar, Quantity::Localisation, Quantity::FlutterSpeed}) {
    if (name == ToString(q)) return q;
  }
  throw std::invalid_argument(
      "quantity must be one of amplification, mu_bar, localisation, flutter_speed (got '" + name +
      "')");
}

PreparedStudy prepare_study(const StudySpec& spec) {
  validate_spec(spec);
  PreparedStudy st;
  st.spec = spec;
  StudySpec& s = st.spec;
  const int n = s.tuned.size();
  const double axis = s.tuned.blades.front().a;
  if (s.response) {
    st.response_table = s.aero.table(n, axis, s.response->k);
    st.response_aero = physical_aero(s.tuned, st.response_table, s.response->k);
    const RowSpectrum sp =
        row_spectrum(s.tuned, st.response_table, st.response_aero, s.backend, true);
    for (const int R : s.response->engine_orders) {
      st.tuned_peaks.push_back(
          band_peak(sp, {R, s.response->wake_amplitude}, s.response->band, s.response->peak));
    }
  }
  if (s.modes) {
    st.modes_table = s.aero.table(n, axis, s.modes->k);
    st.modes_aero = physical_aero(s.tuned, st.modes_table, s.modes->k);
  }
  if (s.flutter) {
    st.flutter_tables = flutter_source(s, st.flutter_tables_path);
    // The source's acoustic resonances (M > 0) as the search grid's breakpoints, as the façade
    // gives them for AeroSource::subsonic (flutter/k_grid.hpp); every sample has the same N.
    st.flutter_breakpoints =
        s.aero.breakpoints(s.tuned.size(), s.flutter->range.k_min, s.flutter->range.k_max);
  }
  return st;
}

std::vector<SampleRecord> run_sample(const PreparedStudy& st, double level, int sample,
                                     std::vector<SampleBlade>* blades) {
  const std::uint64_t seed = sample_seed(st.spec.seed, static_cast<std::uint64_t>(sample));
  std::vector<SampleRecord> out = blank_records(st.spec, level, sample, seed);
  // The row itself: a sampled blade outside its admissible range fails every quantity.
  std::optional<BladeRow> row;
  guarded_records(out, 0, out.size(),
                  [&] { row.emplace(sample_row(st.spec.tuned, st.spec.model, level, seed)); });
  if (!row) return out;
  if (blades) {
    for (int s = 0; s < row->size(); ++s) {
      blades->push_back({level, sample, s, row->blades[static_cast<std::size_t>(s)]});
    }
  }
  std::size_t next = 0;
  if (st.spec.response) {
    response_records(st, *row, out, next);
    next += st.spec.response->engine_orders.size();
  }
  if (st.spec.modes) {
    modes_records(st, *row, out, next);
    next += 2;
  }
  if (st.spec.flutter) flutter_record(st, *row, out[next]);
  return out;
}

StudyResult run_study(const StudySpec& spec, const StudyOptions& options) {
  StudyResult result;
  std::optional<PreparedStudy> st;
  const std::size_t total =
      spec.levels.size() * static_cast<std::size_t>(std::max(spec.samples, 0));
  int threads = 1;
  detail::guarded(result, [&] {
    threads = detail::study_threads(options.threads, total);
    st.emplace(prepare_study(spec));
    result.status = Status::Converged;
  });
  if (!st) return result;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::size_t> items(total);
  for (std::size_t i = 0; i < total; ++i) items[i] = i;
  std::vector<detail::ItemOutput> outputs;
  std::size_t done = 0;
  const auto on_done = [&](std::size_t j) {
    ++done;
    if (!options.on_sample) return;
    SampleProgress p;
    p.done = done;
    p.total = total;
    p.level_index = detail::item_level(spec, items[j]);
    p.sample = detail::item_sample(spec, items[j]);
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    options.on_sample(p);
  };
  detail::guarded(result, [&] { detail::run_items(*st, items, threads, outputs, on_done); });
  if (!result.IsSolutionUsable()) return result;
  detail::finish_study(*st, outputs, threads, 1, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace bladerow
