// Cascade geometry and Whitehead's coefficients for arrays of k and beta
// (aero/cascade_geometry.hpp, aero/whitehead.hpp, aero/coefficients.hpp).
#include <bladerow/bladerow.hpp>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "binding.hpp"

namespace bladerow::python {
namespace {

using namespace pybind11::literals;

constexpr int kSix = 6;  // l_hh, l_ha, l_ah, l_aa, l_wh, l_wa

void store(const AeroCoefficients& c, cplx* out) {
  out[0] = c.l_hh();
  out[1] = c.l_ha();
  out[2] = c.l_ah();
  out[3] = c.l_aa();
  out[4] = c.l_wh();
  out[5] = c.l_wa();
}

/// Raises KeyboardInterrupt (py::error_already_set) when Ctrl-C came in; GIL held.
void check_signals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

/// Coefficients at every (k, beta) of the broadcast shapes; GIL released per chunk of points
/// and signals checked between chunks.
py::array_t<cplx> coefficients(const CascadeGeometry& geometry, const py::array_t<double>& k,
                               const py::array_t<double>& beta, double axis, int terms) {
  geometry.validate();
  const AeroOptions options{terms};
  options.validate();
  py::module_ np = py::module_::import("numpy");
  py::tuple both = np.attr("broadcast_arrays")(k, beta);
  auto kb = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      np.attr("array")(both[0], "dtype"_a = "float64", "order"_a = "C"));
  auto bb = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      np.attr("array")(both[1], "dtype"_a = "float64", "order"_a = "C"));
  std::vector<py::ssize_t> shape(kb.shape(), kb.shape() + kb.ndim());
  shape.push_back(kSix);
  py::array_t<cplx> out(shape);
  const py::ssize_t n = kb.size();
  const double* kp = kb.data();
  const double* bp = bb.data();
  cplx* op = out.mutable_data();
  constexpr py::ssize_t kChunk = 32;
  for (py::ssize_t start = 0; start < n; start += kChunk) {
    const py::ssize_t end = std::min(n, start + kChunk);
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = start; i < end; ++i) {
        store(cascade_coefficients(geometry, kp[i], bp[i], axis, options), op + kSix * i);
      }
    }
    check_signals();
  }
  return out;
}

void store_all(const std::vector<AeroCoefficients>& all, cplx* out) {
  for (std::size_t r = 0; r < all.size(); ++r) store(all[r], out + kSix * r);
}

/// (N, 6) for a scalar k, (len(k), N, 6) for a 1-d array of k.
py::array_t<cplx> coefficients_all(const CascadeGeometry& geometry, const py::object& k, int blades,
                                   double axis, int terms) {
  const AeroOptions options{terms};
  if (py::isinstance<py::float_>(k) || py::isinstance<py::int_>(k)) {
    const double kk = k.cast<double>();
    std::vector<AeroCoefficients> all;
    {
      py::gil_scoped_release release;
      all = cascade_coefficients_all(geometry, kk, blades, axis, options);
    }
    py::array_t<cplx> out({static_cast<py::ssize_t>(all.size()), py::ssize_t{kSix}});
    store_all(all, out.mutable_data());
    return out;
  }
  auto ks = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(k);
  if (!ks || ks.ndim() != 1) throw std::invalid_argument("k: a number or a 1-d array");
  if (blades < 1) throw std::invalid_argument("blades must be >= 1, got " + std::to_string(blades));
  py::array_t<cplx> out({ks.shape(0), static_cast<py::ssize_t>(blades), py::ssize_t{kSix}});
  for (py::ssize_t i = 0; i < ks.shape(0); ++i) {
    std::vector<AeroCoefficients> all;
    {
      py::gil_scoped_release release;
      all = cascade_coefficients_all(geometry, ks.at(i), blades, axis, options);
    }
    store_all(all, out.mutable_data() + i * blades * kSix);
    check_signals();
  }
  return out;
}

}  // namespace

void init_aero(py::module_& m) {
  py::class_<CascadeGeometry>(m, "CascadeGeometry", R"(An infinite cascade of flat plates:
gap_chord = s/c (> 0), stagger [rad] from the axial direction (|stagger| < pi/2). Blade n+1
at s (sin stagger, cos stagger) from blade n. Rotor 12: gap_chord 0.534, stagger 55.6 deg
(the paper's 34.4 deg is to the cascade line).)")
      .def(
          py::init([](double gap_chord, std::optional<double> stagger,
                      std::optional<double> stagger_deg) {
            if (stagger && stagger_deg) {
              throw std::invalid_argument("CascadeGeometry: give stagger or stagger_deg, not both");
            }
            CascadeGeometry g{gap_chord, stagger       ? *stagger
                                         : stagger_deg ? *stagger_deg * M_PI / 180.0
                                                       : 0.0};
            g.validate();
            return g;
          }),
          py::arg("gap_chord") = 1.0, py::arg("stagger") = py::none(),
          py::arg("stagger_deg") = py::none())
      .def_readwrite("gap_chord", &CascadeGeometry::gap_chord)
      .def_readwrite("stagger", &CascadeGeometry::stagger)
      .def("__repr__", [](const CascadeGeometry& g) {
        return "CascadeGeometry(gap_chord=" + std::to_string(g.gap_chord) +
               ", stagger_deg=" + std::to_string(g.stagger * 180.0 / M_PI) + ")";
      });
  m.attr("COEFFICIENTS") = py::make_tuple("l_hh", "l_ha", "l_ah", "l_aa", "l_wh", "l_wa");
  m.def("cascade_coefficients", &coefficients, py::arg("geometry"), py::arg("k"), py::arg("beta"),
        py::arg("elastic_axis") = 0.0, py::arg("terms") = 0,
        R"(Whitehead's six coefficients (Kaza & Kielb eq. 8-9) at every (k, beta) of the
broadcast arrays k (= omega b / V, > 0) and beta (interblade phase angle, rad): complex128
of shape broadcast(k, beta).shape + (6,), last axis COEFFICIENTS = (l_hh, l_ha, l_ah, l_aa,
l_wh, l_wa) about elastic_axis a. terms = 0: the default resolution (~1e-10). Ctrl-C is
checked every 32 points.)");
  m.def("cascade_coefficients_all", &coefficients_all, py::arg("geometry"), py::arg("k"),
        py::arg("blades"), py::arg("elastic_axis") = 0.0, py::arg("terms") = 0,
        R"(The per-r table of a row: beta_r = 2 pi r / N, r = 0 .. N-1, the beta-independent
terms shared. k a number: complex128 (N, 6); k a 1-d array: (len(k), N, 6).)");
  m.def(
      "steady_lift_slope",
      [](const CascadeGeometry& g, int terms) { return steady_lift_slope(g, AeroOptions{terms}); },
      py::arg("geometry"), py::arg("terms") = 0,
      "Steady lift per unit pitch per (1/2 rho V^2 c); 4 (s/c) tanh(pi c/(2 s)) at zero stagger.");
}

}  // namespace bladerow::python
