#pragma once
// Internal: turning a raw eigenvector into a normalised Eigenmode (eigenmode.hpp).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "bladerow/solvers/eigenmode.hpp"
#include "bladerow/structure/dof_model.hpp"

namespace bladerow::detail {

/// The complex factor c such that c * blades is normalised as eigenmode.hpp states.
std::complex<double> mode_normalisation(const Eigen::MatrixXcd& blades);

/// Builds the mode from blade amplitudes X (N x 2) and wave amplitudes Y (N x 2) of the same,
/// un-normalised eigenvector.
Eigenmode make_eigenmode(std::complex<double> gamma, Eigen::MatrixXcd blades,
                         Eigen::MatrixXcd waves);

/// Sorts least stable first (mu_bar descending, then nu_bar descending).
void sort_least_stable_first(std::vector<Eigenmode>& modes);

}  // namespace bladerow::detail
