#pragma once
// The two dense formulations of the mistuned blade-row problem (both kept as references).
//
//  * EMatrix:  Kaza & Kielb 1981 eq. (10)-(14) literally, in travelling-wave coordinates
//              {Y}: P = E^{-1} D E + E^{-1} G E A  (e_matrix_system.hpp).
//  * Physical: blade coordinates {X} = E {Y}: H = D + G A_phys with A_phys = E A E^{-1} the
//              block-circulant aerodynamic matrix (physical_system.hpp). H = E P E^{-1}, so
//              both have the same eigenvalues, and eigenvectors X = E Y.
#include <string>

namespace bladerow {

enum class Formulation { EMatrix, Physical };

/// "e-matrix", "physical".
std::string ToString(Formulation formulation);
/// Inverse of ToString; throws std::invalid_argument listing the admissible names.
Formulation FormulationFromString(const std::string& name);

}  // namespace bladerow
