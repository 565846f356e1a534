// The model types of the Python module: blade properties, rows, mistuning, cascade geometry,
// the problem (structure/*.hpp, aero/cascade_geometry.hpp, problem.hpp, aero_source.hpp).
#include <bladerow/bladerow.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include <pybind11/operators.h>

#include "binding.hpp"

namespace bladerow::python {
namespace {

const BladeField kFields[] = {BladeField::Mu,          BladeField::RAlpha,   BladeField::XAlpha,
                              BladeField::ElasticAxis, BladeField::OmegaH,   BladeField::OmegaAlpha,
                              BladeField::ZetaH,       BladeField::ZetaAlpha};

py::dict to_dict(const BladeProperties& blade) {
  py::dict d;
  for (BladeField f : kFields) d[py::str(ToString(f))] = get_field(blade, f);
  return d;
}

/// Fields of `d` (names as BladeProperties', "elastic_axis" for "a") over `base`; an unknown
/// key is a ValueError naming it.
BladeProperties from_dict(const py::dict& d, BladeProperties base = {}) {
  for (auto item : d) {
    set_field(base, BladeFieldFromString(py::str(item.first)), item.second.cast<double>());
  }
  return base;
}

py::array_t<double> field_values(const BladeRow& row, const std::string& name) {
  const BladeField f = BladeFieldFromString(name);
  py::array_t<double> out(row.size());
  auto v = out.mutable_unchecked<1>();
  for (int s = 0; s < row.size(); ++s) v(s) = get_field(row.blades[static_cast<size_t>(s)], f);
  return out;
}

/// A row from per-field arrays (each of length N, or a scalar for every blade) over `base`.
BladeRow row_from_arrays(const py::dict& fields, const std::string& dof,
                         std::optional<double> omega0, const BladeProperties& base) {
  std::vector<std::pair<BladeField, py::array_t<double, py::array::forcecast>>> columns;
  py::ssize_t n = -1;
  for (auto item : fields) {
    const std::string name = py::str(item.first);
    auto a = py::array_t<double, py::array::forcecast>::ensure(item.second);
    if (!a || a.ndim() > 1) throw std::invalid_argument("row field '" + name + "': not 1-d");
    if (a.ndim() == 1) {
      if (n >= 0 && a.shape(0) != n) {
        throw std::invalid_argument("row field '" + name + "': " + std::to_string(a.shape(0)) +
                                    " values, the other fields have " + std::to_string(n));
      }
      n = a.shape(0);
    }
    columns.emplace_back(BladeFieldFromString(name), a);
  }
  if (n < 0) throw std::invalid_argument("row_from_arrays: no field is an array (N unknown)");
  BladeRow row = make_tuned_row(static_cast<int>(n), base, DofModelFromString(dof));
  for (auto& [field, a] : columns) {
    for (py::ssize_t s = 0; s < n; ++s) {
      const double v = a.ndim() == 0 ? *a.data() : a.at(s);
      set_field(row.blades[static_cast<size_t>(s)], field, v);
    }
  }
  row.omega0 = omega0;
  row.validate();
  return row;
}

py::array_t<double> to_array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

void bind_blade(py::module_& m) {
  py::class_<BladeProperties>(m, "BladeProperties", R"(One blade: the typical section of
Kaza & Kielb 1981, fig. 2, eq. (7), (11). mu = m/(pi rho b^2); r_alpha radius of gyration
about the elastic axis [b]; x_alpha static unbalance [b], c.g. aft positive; a elastic axis
[b aft of mid-chord]; omega_h, omega_alpha uncoupled frequencies (any common unit; only
ratios to omega0 matter); zeta_h, zeta_alpha structural damping ratios, K (1 + 2 i zeta).)")
      .def(py::init([](double mu, double r_alpha, double x_alpha, double a, double omega_h,
                       double omega_alpha, double zeta_h, double zeta_alpha) {
             BladeProperties b{mu, r_alpha, x_alpha, a, omega_h, omega_alpha, zeta_h, zeta_alpha};
             b.validate();
             return b;
           }),
           py::arg("mu") = 1.0, py::arg("r_alpha") = 0.5, py::arg("x_alpha") = 0.0,
           py::arg("a") = 0.0, py::arg("omega_h") = 1.0, py::arg("omega_alpha") = 1.0,
           py::arg("zeta_h") = 0.0, py::arg("zeta_alpha") = 0.0,
           "Validated (ValueError naming the field and its range).")
      .def_static(
          "from_dict",
          [](const py::dict& d) {
            BladeProperties b = from_dict(d);
            b.validate();
            return b;
          },
          py::arg("fields"), "From {'mu': ..., 'omega_h': ...}; missing fields keep defaults.")
      .def("to_dict", &to_dict)
      .def_readwrite("mu", &BladeProperties::mu)
      .def_readwrite("r_alpha", &BladeProperties::r_alpha)
      .def_readwrite("x_alpha", &BladeProperties::x_alpha)
      .def_readwrite("a", &BladeProperties::a)
      .def_readwrite("omega_h", &BladeProperties::omega_h)
      .def_readwrite("omega_alpha", &BladeProperties::omega_alpha)
      .def_readwrite("zeta_h", &BladeProperties::zeta_h)
      .def_readwrite("zeta_alpha", &BladeProperties::zeta_alpha)
      .def("validate", &BladeProperties::validate)
      .def("moved_to_axis", &move_elastic_axis, py::arg("a"),
           "The blade with its elastic axis at a, c.g. and gyration about it kept.")
      .def(py::self == py::self)
      .def("__repr__", [](const BladeProperties& b) {
        return "BladeProperties(" + py::repr(to_dict(b)).cast<std::string>() + ")";
      });
}

void bind_row(py::module_& m) {
  py::class_<BladeRow>(m, "BladeRow", R"(A row of N >= 2 blades (blade s+1 next to blade s in
the direction the interblade phase angle advances). dof: 'coupled', 'torsion-only',
'bending-only'. omega0: the reference frequency, None = mean omega_alpha (eq. 11).)")
      .def(py::init([](std::vector<BladeProperties> blades, const std::string& dof,
                       std::optional<double> omega0) {
             BladeRow row{std::move(blades), DofModelFromString(dof), omega0};
             row.validate();
             return row;
           }),
           py::arg("blades"), py::arg("dof") = "coupled", py::arg("omega0") = py::none())
      .def_property_readonly("blades", [](const BladeRow& r) { return r.blades; })
      .def_property_readonly("dof", [](const BladeRow& r) { return ToString(r.dof); })
      .def_readwrite("omega0", &BladeRow::omega0)
      .def("__len__", &BladeRow::size)
      .def("field", &field_values, py::arg("name"),
           "The per-blade values of one field (float64, length N).")
      .def(
          "with_values",
          [](const BladeRow& r, const std::string& name, const std::vector<double>& values) {
            return set_blade_values(r, BladeFieldFromString(name), values);
          },
          py::arg("field"), py::arg("values"), "A copy with field f_s = values[s].")
      .def("reference_frequency", &reference_frequency)
      .def("is_tuned", &is_tuned)
      .def("validate", &BladeRow::validate)
      .def("__repr__", [](const BladeRow& r) {
        return "BladeRow(N=" + std::to_string(r.size()) + ", dof='" + ToString(r.dof) + "')";
      });
  m.def(
      "tuned_row",
      [](int blades, const BladeProperties& blade, const std::string& dof) {
        return make_tuned_row(blades, blade, DofModelFromString(dof));
      },
      py::arg("blades"), py::arg("blade"), py::arg("dof") = "coupled", "N identical blades.");
  m.def("row_from_arrays", &row_from_arrays, py::arg("fields"), py::arg("dof") = "coupled",
        py::arg("omega0") = py::none(), py::arg("base") = BladeProperties{},
        "A row from {'omega_alpha': array, 'mu': 258.5, ...}: arrays of length N (at least "
        "one), scalars for every blade, missing fields from `base`.");
}

void bind_mistuning(py::module_& m) {
  m.def(
      "alternating_deviations",
      [](int n, double delta) { return to_array(alternating_deviations(n, delta)); },
      py::arg("blades"), py::arg("delta"), "+delta/2 on even blades, -delta/2 on odd ones.");
  m.def(
      "random_normal_deviations",
      [](int n, double sigma, std::uint64_t seed) {
        return to_array(random_normal_deviations(n, sigma, seed));
      },
      py::arg("blades"), py::arg("sigma"), py::arg("seed"),
      "sigma z_s, z the library's portable standard-normal sequence of `seed`.");
  m.def(
      "rogue_blade_deviations",
      [](int n, int blade, double delta) {
        return to_array(rogue_blade_deviations(n, blade, delta));
      },
      py::arg("blades"), py::arg("blade"), py::arg("delta"));
  m.def(
      "apply_deviations",
      [](const BladeRow& row, const std::string& field, const std::vector<double>& d,
         const std::string& scale) {
        return apply_deviations(row, BladeFieldFromString(field), d,
                                MistuningScaleFromString(scale));
      },
      py::arg("row"), py::arg("field"), py::arg("deviations"), py::arg("scale") = "relative",
      "relative: f_s (1 + d_s); absolute: f_s + d_s. The result is validated.");
  m.def(
      "mistune",
      [](const BladeRow& row, const std::string& kind, const std::string& field, double level,
         std::uint64_t seed, int blade, const std::string& scale) {
        MistuningSpec spec;
        spec.kind = MistuningKindFromString(kind);
        spec.field = BladeFieldFromString(field);
        spec.scale = MistuningScaleFromString(scale);
        spec.level = level;
        spec.seed = seed;
        spec.blade = blade;
        return apply_mistuning(row, spec);
      },
      py::arg("row"), py::arg("kind"), py::arg("field") = "omega_alpha", py::arg("level") = 0.0,
      py::arg("seed") = 0, py::arg("blade") = 0, py::arg("scale") = "relative",
      "kind: 'alternating' (level = delta), 'random-normal' (level = sigma, seed), "
      "'rogue-blade' (level = delta on `blade`), 'none'.");
}

}  // namespace

void init_model(py::module_& m) {
  bind_blade(m);
  bind_row(m);
  bind_mistuning(m);
}

}  // namespace bladerow::python
