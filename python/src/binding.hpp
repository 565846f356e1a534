#pragma once
// Shared pieces of the Python module `bladerow` (python/src/*.cpp, issue 17): the per-part
// init functions and the NumPy conversions.
//
// Arrays. Complex results are complex128, real ones float64, indices int64. Two kinds:
//  * views: an array over memory held by a result object (its `base` is that object, owndata
//    False): no copy, alive as long as the array is (ForcedResponse blades/waves);
//  * owned buffers: an Eigen object moved to the heap and handed to NumPy through a capsule
//    (`base` is the capsule): the solver's own buffer, no copy (see to_numpy below).
// Stacked arrays (n modes x N blades x 2) are assembled once per result: one copy.
#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <complex>
#include <string>
#include <utility>

namespace bladerow::python {

namespace py = pybind11;
using cplx = std::complex<double>;

void init_model(py::module_& m);
void init_aero(py::module_& m);
void init_results(py::module_& m);
void init_analysis(py::module_& m);
void init_statistics(py::module_& m);

/// The Eigen matrix moved to the heap, viewed by NumPy (column-major strides), freed with
/// the capsule that is the array's base: no copy of the solver's buffer.
template <typename Matrix>
py::array to_numpy(Matrix&& matrix) {
  using M = std::decay_t<Matrix>;
  using Scalar = typename M::Scalar;
  auto* owned = new M(std::forward<Matrix>(matrix));
  py::capsule free_it(owned, [](void* p) { delete static_cast<M*>(p); });
  const auto s = static_cast<py::ssize_t>(sizeof(Scalar));
  if (M::ColsAtCompileTime == 1) {
    return py::array_t<Scalar>({static_cast<py::ssize_t>(owned->rows())}, {s}, owned->data(),
                               free_it);
  }
  return py::array_t<Scalar>(
      {static_cast<py::ssize_t>(owned->rows()), static_cast<py::ssize_t>(owned->cols())},
      {s, s * static_cast<py::ssize_t>(owned->rows())}, owned->data(), free_it);
}

/// A read-only view of a column-major complex matrix held by `owner` (no copy).
inline py::array view_of(const Eigen::MatrixXcd& matrix, py::handle owner) {
  const auto s = static_cast<py::ssize_t>(sizeof(cplx));
  py::array_t<cplx> view(
      {static_cast<py::ssize_t>(matrix.rows()), static_cast<py::ssize_t>(matrix.cols())},
      {s, s * static_cast<py::ssize_t>(matrix.rows())}, matrix.data(), owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(view);
}

}  // namespace bladerow::python
