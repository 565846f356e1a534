#pragma once
// Dense block-circulant matrices from their Fourier symbol (the per-r blocks).
//
// Convention (the same as dft_matrix.hpp): a block-circulant matrix C with d x d blocks whose
// travelling-wave image is blockdiag(S_0, ..., S_{N-1}) satisfies C = E blockdiag(S_r) E^{-1},
// i.e. block (s, t) of C is
//   C_{s,t} = c_{(s - t) mod N},   c_m = (1/N) sum_r S_r e^{2 pi i r m / N}    (inverse DFT)
// and conversely S_r = sum_m c_m e^{-2 pi i r m / N}. For the aerodynamic matrices S_r = A_r,
// c_m is the influence of blade t = s - m's motion on blade s's loads.
#include <Eigen/Core>
#include <vector>

namespace bladerow {

/// The dense (N d) x (N d) matrix of the symbol {S_r}, r = 0 .. N-1 (all d x d, N >= 1).
Eigen::MatrixXcd dense_block_circulant(const std::vector<Eigen::MatrixXcd>& symbol);

/// The influence blocks c_m, m = 0 .. N-1 (inverse DFT of the symbol).
std::vector<Eigen::MatrixXcd> block_circulant_columns(const std::vector<Eigen::MatrixXcd>& symbol);

/// The symbol S_r of a dense block-circulant matrix with d x d blocks, read from its first
/// block column (block (m, 0) = c_m). The matrix is not checked for being block-circulant.
std::vector<Eigen::MatrixXcd> block_circulant_symbol(const Eigen::MatrixXcd& matrix, int dofs);

}  // namespace bladerow
