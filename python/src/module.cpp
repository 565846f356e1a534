// The Python module `bladerow` (issue 17): the façade of bladerow.hpp for NumPy users.
// Exceptions of the calls that validate their input (rows, geometry, coefficients) map as
//   std::invalid_argument, std::domain_error  -> ValueError   (the library's message)
//   std::out_of_range                         -> IndexError
//   std::bad_alloc                            -> MemoryError
//   SingularSystemError                       -> bladerow.SingularSystemError (ArithmeticError)
//   other std::exception                      -> RuntimeError
// The solve_* calls do not raise for a failed solve: their result carries the status.
#include <bladerow/bladerow.hpp>
#include <bladerow/operators/singular_system_error.hpp>

#include "binding.hpp"

namespace py = pybind11;

PYBIND11_MODULE(bladerow, m) {
  m.doc() =
      "bladerow: flutter and forced response of mistuned blade rows (Kaza & Kielb, AIAA 1981).\n"
      "\n"
      "Conventions (those of the C++ library, bladerow/bladerow.hpp):\n"
      "  lengths in semichords b; k = omega b / V (low k = high speed); h/b positive down,\n"
      "  alpha positive nose up about the elastic axis a (semichords aft of mid-chord);\n"
      "  beta_r = 2 pi r / N, blade n moves e^{i n beta} times blade 0, time e^{i omega t};\n"
      "  gamma = (omega0/omega)^2, i/sqrt(gamma) = mu_bar + i nu_bar, mu_bar > 0 unstable;\n"
      "  flutter speed V_F/(b omega0) = nu_bar_F / k_F (eq. 13); omega0 = mean omega_alpha.\n"
      "Arrays: complex128 where complex, float64 otherwise. The solve_* calls release the GIL;\n"
      "Ctrl-C during one is delivered when it returns (KeyboardInterrupt, result dropped; on\n"
      "Python tables at the next table);\n"
      "cascade_coefficients / cascade_coefficients_all over arrays check for it between points.";
  m.attr("__version__") = bladerow::version();
  py::register_exception<bladerow::SingularSystemError>(m, "SingularSystemError",
                                                        PyExc_ArithmeticError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::domain_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  bladerow::python::init_model(m);
  bladerow::python::init_aero(m);
  bladerow::python::init_results(m);
  bladerow::python::init_analysis(m);
  bladerow::python::init_statistics(m);
}
