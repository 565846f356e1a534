#include "bladerow/solvers/formulation.hpp"

#include <stdexcept>

namespace bladerow {

std::string ToString(Formulation formulation) {
  return formulation == Formulation::EMatrix ? "e-matrix" : "physical";
}

Formulation FormulationFromString(const std::string& name) {
  if (name == "e-matrix") return Formulation::EMatrix;
  if (name == "physical") return Formulation::Physical;
  throw std::invalid_argument("formulation must be e-matrix or physical (got '" + name + "')");
}

}  // namespace bladerow
