#include "bladerow/statistics/row_spectrum.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <stdexcept>

#include "bladerow/operators/dft_matrix.hpp"
#include "bladerow/solvers/physical_system.hpp"
#include "linalg/dense_eigen.hpp"
#include "solvers/model_blocks.hpp"

namespace bladerow {

std::string ToString(SpectrumBackend backend) {
  return backend == SpectrumBackend::Lapack ? "lapack" : "eigen";
}

SpectrumBackend SpectrumBackendFromString(const std::string& name) {
  if (name == "lapack") return SpectrumBackend::Lapack;
  if (name == "eigen") return SpectrumBackend::Eigen;
  throw std::invalid_argument("spectrum backend must be lapack or eigen (got '" + name + "')");
}

namespace {

/// The eigen-decomposition (and modal wake) of out.system.
void decompose(RowSpectrum& out, SpectrumBackend backend, bool vectors) {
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
}

}  // namespace

RowSpectrum row_spectrum(const BladeRow& row, const AeroTable& table, double k,
                         SpectrumBackend backend, bool vectors) {
  RowSpectrum out{assemble_system(row, table, Formulation::Physical), k, {}, {}, {}};
  decompose(out, backend, vectors);
  return out;
}

bool PhysicalAero::fits(const BladeRow& row) const {
  if (row.size() != blades || row.dof != dof) return false;
  for (const BladeProperties& b : row.blades) {
    if (!(b.a == axis)) return false;
  }
  return true;
}

PhysicalAero physical_aero(const BladeRow& row, const AeroTable& table, double k) {
  if (!has_common_elastic_axis(row)) {
    throw std::invalid_argument("physical_aero: the row's blades must share one elastic axis");
  }
  PhysicalSystem sys = assemble_physical(row, table);
  PhysicalAero out;
  out.blades = row.size();
  out.dof = row.dof;
  out.axis = row.blades.front().a;
  out.k = k;
  out.A_phys = std::move(sys.A_phys);
  out.F_wake = std::move(sys.F_wake);
  out.to_waves = dft_matrix_inverse(row.size(), dofs_per_blade(row.dof));
  return out;
}

RowSpectrum row_spectrum(const BladeRow& row, const AeroTable& table, const PhysicalAero& aero,
                         SpectrumBackend backend, bool vectors) {
  if (!aero.fits(row)) return row_spectrum(row, table, aero.k, backend, vectors);
  // physical_system.cpp's (10') with the cached A_phys and F_wake: the same expressions.
  PhysicalSystem sys = detail::structural_system<PhysicalSystem>(row, table, "row_spectrum");
  const auto g = sys.G.diagonal().asDiagonal();
  Eigen::MatrixXcd h = sys.D;
  h.noalias() += g * aero.A_phys;
  Eigen::MatrixXcd wake_rhs = -(g * aero.F_wake);
  const Eigen::Index n = h.rows();
  RowSpectrum out{
      AeroelasticSystem{Formulation::Physical, row.size(), row.dof, DenseOperator(std::move(h)),
                        std::move(wake_rhs), Eigen::MatrixXcd::Identity(n, n), aero.to_waves},
      aero.k,
      {},
      {},
      {}};
  decompose(out, backend, vectors);
  return out;
}

}  // namespace bladerow
