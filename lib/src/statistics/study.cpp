// The Monte Carlo study driver (statistics/study.hpp).
#include "bladerow/statistics/study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "bladerow/aero/aero_interpolant.hpp"
#include "bladerow/analysis.hpp"
#include "bladerow/statistics/counter_random.hpp"
#include "bladerow/statistics/least_stable_mode.hpp"
#include "facade/checks.hpp"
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
  if (s.flutter) detail::require(detail::k_range_error(s.flutter->range));
}

/// A thread-safe table source for the flutter searches of the samples.
AeroTableFn flutter_source(StudySpec& spec) {
  const FlutterRange& r = spec.flutter->range;
  const int n = spec.tuned.size();
  const double axis = spec.tuned.blades.front().a;
  if (const std::optional<CascadeGeometry> g = spec.aero.geometry()) {
    // The façade's interpolant (AeroSource::flutter_tables builds the same one); its
    // evaluation is const, so the samples share it without a lock.
    return interpolated_whitehead_aero(*g, n, axis, r.k_min, r.k_max);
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
    const RowSpectrum sp = row_spectrum(row, st.response_table, r.k, st.spec.backend, true);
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
    const RowSpectrum sp =
        row_spectrum(row, st.modes_table, st.spec.modes->k, st.spec.backend, false);
    const LeastStableMode m = least_stable_mode(sp);
    out[first].value = m.frequency.mu_bar;
    out[first + 1].value = m.inverse_ipr;
  });
}

/// Fills rec (the façade does not throw: its status is the record's).
void flutter_record(const PreparedStudy& st, const BladeRow& row, SampleRecord& rec) {
  Problem p(row, AeroSource::tables(st.flutter_tables, "study tables"));
  p.k_range = st.spec.flutter->range;
  const FlutterResult f = solve_flutter(p, st.spec.flutter->options);
  rec.status = f.status;
  if (!f.IsSolutionUsable()) {
    rec.message = f.message;
    return;
  }
  if (const FlutterCrossing* c = f.search.critical()) {
    rec.k = c->k;
    rec.value = c->speed;
  } else {
    rec.value = f.search.status == FlutterStatus::StableOverRange ? kInf : 0.0;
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
    const RowSpectrum sp = row_spectrum(s.tuned, st.response_table, s.response->k, s.backend, true);
    for (const int R : s.response->engine_orders) {
      st.tuned_peaks.push_back(
          band_peak(sp, {R, s.response->wake_amplitude}, s.response->band, s.response->peak));
    }
  }
  if (s.modes) st.modes_table = s.aero.table(n, axis, s.modes->k);
  if (s.flutter) st.flutter_tables = flutter_source(s);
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
  detail::guarded(result, [&] {
    if (options.threads < 0) {
      throw std::invalid_argument("StudyOptions: threads must be >= 0 (got " +
                                  std::to_string(options.threads) + ")");
    }
    st.emplace(prepare_study(spec));
    result.status = Status::Converged;
  });
  if (!st) return result;
  const auto start = std::chrono::steady_clock::now();
  const std::size_t levels = spec.levels.size();
  const std::size_t per_level = static_cast<std::size_t>(spec.samples);
  const std::size_t total = levels * per_level;
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = static_cast<int>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, total));
  std::vector<std::vector<SampleRecord>> slots(total);
  std::vector<std::vector<SampleBlade>> blade_slots(spec.keep_blades ? total : 0);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto work = [&] {
    for (std::size_t item = next++; item < total; item = next++) {
      const int level_index = static_cast<int>(item / per_level);
      const int sample = static_cast<int>(item % per_level);
      slots[item] = run_sample(*st, spec.levels[static_cast<std::size_t>(level_index)], sample,
                               spec.keep_blades ? &blade_slots[item] : nullptr);
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (options.on_sample) {
        SampleProgress p;
        p.done = done;
        p.total = total;
        p.level_index = level_index;
        p.sample = sample;
        p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        options.on_sample(p);
      }
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  for (auto& s : slots) result.records.insert(result.records.end(), s.begin(), s.end());
  for (auto& b : blade_slots) result.blades.insert(result.blades.end(), b.begin(), b.end());
  result.tuned_peaks = st->tuned_peaks;
  result.threads = threads;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t failed = 0;
  for (const SampleRecord& r : result.records)
    failed += r.status == Status::Converged || r.status == Status::Uncertified ? 0 : 1;
  result.message = std::to_string(total) + " samples (" + std::to_string(levels) + " levels x " +
                   std::to_string(per_level) + ") on " + std::to_string(threads) + " threads, " +
                   std::to_string(failed) + " failed records";
  return result;
}

}  // namespace bladerow
