#include "bladerow/flutter/eigen_strategy.hpp"

#include <stdexcept>

#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/solvers/tuned.hpp"

namespace bladerow {

std::string ToString(EigenBackend backend) {
  switch (backend) {
    case EigenBackend::DenseEMatrix:
      return "dense-e-matrix";
    case EigenBackend::DensePhysical:
      return "dense-physical";
    case EigenBackend::Tuned:
      return "tuned";
    case EigenBackend::Automatic:
      return "automatic";
  }
  throw std::invalid_argument("ToString(EigenBackend): unknown value");
}

EigenBackend EigenBackendFromString(const std::string& name) {
  for (EigenBackend b : {EigenBackend::DenseEMatrix, EigenBackend::DensePhysical,
                         EigenBackend::Tuned, EigenBackend::Automatic}) {
    if (name == ToString(b)) return b;
  }
  throw std::invalid_argument("EigenBackend: '" + name +
                              "' is not one of dense-e-matrix, dense-physical, tuned, automatic");
}

EigenStrategy make_eigen_strategy(EigenBackend backend) {
  switch (backend) {
    case EigenBackend::DenseEMatrix:
      return {ToString(backend), [](const BladeRow& row, const AeroTable& table) {
                return eigen_e_matrix(row, table);
              }};
    case EigenBackend::DensePhysical:
      return {ToString(backend), [](const BladeRow& row, const AeroTable& table) {
                return eigen_physical(row, table);
              }};
    case EigenBackend::Tuned:
      return {ToString(backend),
              [](const BladeRow& row, const AeroTable& table) { return eigen_tuned(row, table); }};
    case EigenBackend::Automatic:
      return {ToString(backend), [](const BladeRow& row, const AeroTable& table) {
                return is_tuned(row) ? eigen_tuned(row, table) : eigen_physical(row, table);
              }};
  }
  throw std::invalid_argument("make_eigen_strategy: unknown EigenBackend");
}

}  // namespace bladerow
