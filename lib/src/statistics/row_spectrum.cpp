#include "bladerow/statistics/row_spectrum.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <stdexcept>

#include "linalg/dense_eigen.hpp"

namespace bladerow {

std::string ToString(SpectrumBackend backend) {
  return backend == SpectrumBackend::Lapack ? "lapack" : "eigen";
}

SpectrumBackend SpectrumBackendFromString(const std::string& name) {
  if (name == "lapack") return SpectrumBackend::Lapack;
  if (name == "eigen") return SpectrumBackend::Eigen;
  throw std::invalid_argument("spectrum backend must be lapack or eigen (got '" + name + "')");
}

RowSpectrum row_spectrum(const BladeRow& row, const AeroTable& table, double k,
                         SpectrumBackend backend, bool vectors) {
  RowSpectrum out{assemble_system(row, table, Formulation::Physical), k, {}, {}, {}};
  const Eigen::MatrixXcd& h = out.system.op.dense();
  if (backend == SpectrumBackend::Lapack) {
    detail::DenseEigenDecomposition d = detail::dense_eigen(
        h, vectors ? detail::EigenvectorSides::Right : detail::EigenvectorSides::None);
    out.gamma = std::move(d.values);
    out.vectors = std::move(d.right);
  } else {
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(h, vectors);
    if (es.info() != Eigen::Success) {
      throw std::runtime_error("row_spectrum: Eigen's complex eigen-solver did not converge");
    }
    out.gamma = es.eigenvalues();
    if (vectors) out.vectors = es.eigenvectors();
  }
  if (vectors) {
    out.modal_wake = Eigen::PartialPivLU<Eigen::MatrixXcd>(out.vectors).solve(out.system.wake_rhs);
  }
  return out;
}

}  // namespace bladerow
