#pragma once
// The travelling-wave transformation [E] of Kaza & Kielb 1981, eq. (2)-(4).
//
//   X_s = sum_{r=0}^{N-1} Y_r e^{i beta_r s},  beta_r = 2 pi r / N          (2)
//   {X} = [E]{Y},  E(s, r) = e^{2 pi i s r / N}  on each degree of freedom   (3), (4)
//
// X stacks the blades (blade-major: X = (h_0, alpha_0, h_1, alpha_1, ...) for d = 2 dofs per
// blade), Y stacks the travelling-wave amplitudes in the same order (Y_0, Y_1, ...). Blade s+1
// leads blade s by beta_r in wave r (time dependence e^{i omega t}). So [E] = F (x) I_d with F
// the N x N matrix above (the "inverse DFT" sign, no scaling), and
//   [E]^{-1} = [E]^H / N,   Y_r = (1/N) sum_s X_s e^{-2 pi i s r / N}.
// Phases are computed from (s r mod N) so they are exact to rounding for any N.
#include <Eigen/Core>
#include <complex>

namespace bladerow {

/// e^{2 pi i (s r mod N) / N}; N >= 1.
std::complex<double> dft_phase(long long s, long long r, int blades);

/// [E] of eq. (4): (N d) x (N d); blades >= 1, dofs >= 1.
Eigen::MatrixXcd dft_matrix(int blades, int dofs);

/// [E]^{-1} = [E]^H / N.
Eigen::MatrixXcd dft_matrix_inverse(int blades, int dofs);

}  // namespace bladerow
