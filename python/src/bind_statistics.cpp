// Monte Carlo mistuning studies (statistics/study.hpp, random_model.hpp, sample_record.hpp):
// run_study over a tuned row with a random model given as a list of dicts, its records as
// NumPy columns (samples.csv's names), and the single-sample pieces (sample_seed, sample_row)
// to recompute one sample on its own.
#include <bladerow/statistics/counter_random.hpp>
#include <bladerow/statistics/random_model.hpp>
#include <bladerow/statistics/study.hpp>
#include <optional>
#include <vector>

#include <pybind11/eigen.h>

#include "binding.hpp"

namespace bladerow::python {
namespace {

/// [{'field': 'omega_alpha', 'distribution': 'normal', 'scale': 'relative',
///   'sigma_ratio': 1.0, 'truncation': 3.0}, ...] (+ an optional P x P correlation).
RandomModel random_model(const py::list& properties, std::optional<Eigen::MatrixXd> correlation) {
  RandomModel model;
  for (py::handle item : properties) {
    const py::dict d = py::reinterpret_borrow<py::dict>(item);
    PropertyModel p;
    for (auto kv : d) {
      const std::string key = py::str(kv.first);
      if (key == "field")
        p.field = BladeFieldFromString(kv.second.cast<std::string>());
      else if (key == "distribution")
        p.distribution = DistributionFromString(kv.second.cast<std::string>());
      else if (key == "scale")
        p.scale = MistuningScaleFromString(kv.second.cast<std::string>());
      else if (key == "sigma_ratio")
        p.sigma_ratio = kv.second.cast<double>();
      else if (key == "truncation")
        p.truncation = kv.second.cast<double>();
      else
        throw std::invalid_argument("random model: unknown key '" + key +
                                    "' (field, distribution, scale, sigma_ratio, truncation)");
    }
    model.properties.push_back(p);
  }
  if (correlation) model.correlation = *correlation;
  model.validate();
  return model;
}

/// The records as columns: level, sample, seed, R, k, value, blade, omega_ratio (arrays),
/// quantity and status (lists of the library's names), message (list).
py::dict columns(const std::vector<SampleRecord>& records) {
  const auto n = static_cast<py::ssize_t>(records.size());
  py::array_t<double> level(n), k(n), value(n), omega(n);
  py::array_t<std::int64_t> sample(n), r(n), blade(n);
  py::array_t<std::uint64_t> seed(n);
  py::list quantity, status, message;
  for (py::ssize_t i = 0; i < n; ++i) {
    const SampleRecord& s = records[static_cast<std::size_t>(i)];
    level.mutable_at(i) = s.level;
    sample.mutable_at(i) = s.sample;
    seed.mutable_at(i) = s.seed;
    r.mutable_at(i) = s.R;
    k.mutable_at(i) = s.k;
    value.mutable_at(i) = s.value;
    blade.mutable_at(i) = s.blade;
    omega.mutable_at(i) = s.omega_ratio;
    quantity.append(ToString(s.quantity));
    status.append(ToString(s.status));
    message.append(s.message);
  }
  py::dict d;
  d["level"] = level, d["sample"] = sample, d["seed"] = seed, d["quantity"] = quantity;
  d["R"] = r, d["k"] = k, d["value"] = value, d["blade"] = blade, d["omega_ratio"] = omega;
  d["status"] = status, d["message"] = message;
  return d;
}

StudyResult study(const BladeRow& tuned, const CascadeGeometry& geometry,
                  const py::list& properties, std::vector<double> levels, int samples,
                  std::uint64_t seed, std::optional<double> modes_k,
                  std::optional<py::tuple> flutter_range, std::optional<py::tuple> response,
                  int threads, std::optional<Eigen::MatrixXd> correlation, double mach) {
  StudySpec spec;
  spec.tuned = tuned;
  spec.aero = mach == 0.0 ? AeroSource::whitehead(geometry) : AeroSource::subsonic(geometry, mach);
  spec.model = random_model(properties, std::move(correlation));
  spec.levels = std::move(levels);
  spec.samples = samples;
  spec.seed = seed;
  if (modes_k) spec.modes = StudyModes{*modes_k};
  if (flutter_range) {
    StudyFlutter f;
    f.range = {(*flutter_range)[0].cast<double>(), (*flutter_range)[1].cast<double>(),
               (*flutter_range)[2].cast<int>()};
    spec.flutter = f;
  }
  if (response) {  // (k, [engine orders], (omega_min, omega_max, points))
    StudyResponse s;
    s.k = (*response)[0].cast<double>();
    s.engine_orders = (*response)[1].cast<std::vector<int>>();
    const auto band = (*response)[2].cast<py::tuple>();
    s.band = {band[0].cast<double>(), band[1].cast<double>(), band[2].cast<int>()};
    spec.response = s;
  }
  StudyOptions options;
  options.threads = threads;
  py::gil_scoped_release release;
  return run_study(spec, options);
}

}  // namespace

void init_statistics(py::module_& m) {
  py::class_<StudyResult, Summary>(m, "StudyResult", R"(A Monte Carlo study's records
(samples.csv's long form, statistics/sample_record.hpp): `records` a dict of columns
level, sample, seed, quantity ('amplification', 'mu_bar', 'localisation', 'flutter_speed'),
R, k, value, blade, omega_ratio, status, message (-1 / NaN where a field does not apply;
flutter_speed +inf: stable over the range, 0: unstable at k_max).)")
      .def_property_readonly("records", [](const StudyResult& r) { return columns(r.records); })
      .def_readonly("threads", &StudyResult::threads)
      .def_readonly("flutter_tables_path", &StudyResult::flutter_tables_path,
                    "The tables the flutter searches read: 'whitehead-interpolant', "
                    "'subsonic-interpolant' (mach > 0, at least 32 searches) or 'direct (why)'.");
  m.def("run_study", &study, py::arg("tuned"), py::arg("geometry"), py::arg("properties"),
        py::arg("levels"), py::arg("samples"), py::arg("seed") = 0, py::arg("modes_k") = py::none(),
        py::arg("flutter_range") = py::none(), py::arg("response") = py::none(),
        py::arg("threads") = 1, py::arg("correlation") = py::none(), py::arg("mach") = 0.0,
        R"(Sample i of level sigma: the tuned row with d_s,p = sigma sigma_ratio_p w_s,p from
sample_seed(seed, i) alone (random_model.hpp), then the least stable mode at modes_k, the
flutter speed over flutter_range = (k_min, k_max, points), the amplification of
response = (k, [R, ...], (omega_min, omega_max, points)). properties: a list of dicts
{'field', 'distribution' ('normal' | 'uniform' | 'truncated-normal'), 'scale', 'sigma_ratio',
'truncation'}. mach > 0: the subsonic cascade (Problem(mach=...)'s theory; ValueError
outside [0, 1)). Releases the GIL; the same records for any `threads`.)");
  m.def("sample_seed", &sample_seed, py::arg("seed"), py::arg("sample"));
  m.def(
      "sample_row",
      [](const BladeRow& tuned, const py::list& properties, double sigma, std::uint64_t seed) {
        return sample_row(tuned, random_model(properties, std::nullopt), sigma, seed);
      },
      py::arg("tuned"), py::arg("properties"), py::arg("sigma"), py::arg("sample_seed"),
      "The row of one sample (the study's sample i: sample_seed(seed, i)).");
}

}  // namespace bladerow::python
