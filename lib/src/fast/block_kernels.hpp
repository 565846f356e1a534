#pragma once
// Internal: loops over the N small d x d blocks of a symbol, stored flat (block r row-major
// at [r d^2, (r+1) d^2)). Written out for d = 1 and 2 (the only sizes of the blade-row
// problem: single-DOF and coupled bending-torsion) with a generic fallback.
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace bladerow::detail {

using cd = std::complex<double>;

/// x_r <- S_r x_r for r = 0 .. n-1 (x blade-major, n d values), in place.
void multiply_blocks(int n, int d, const cd* sym, cd* x);

/// Split layout (component i of x_r at x[i n + r]): x_r <- scale S_r x_r, in place.
void multiply_blocks_split(int n, int d, const cd* sym, double scale, cd* x);

/// Interleaved <-> split copies (x blade-major, n d values).
void deinterleave(int n, int d, const cd* in, cd* out);
/// out += in (split -> interleaved) when `accumulate`, else out = in.
void interleave(int n, int d, const cd* in, cd* out, bool accumulate);

/// out_r = (S_r - sigma I)^{-1}; returns min_r 1 / (||out_r||_1 (scale + |sigma|)) with
/// scale = max_r ||S_r||_1 (0 if some block is exactly singular or not finite).
double invert_blocks(int n, int d, const cd* sym, cd sigma, cd* out);

/// max_r ||S_r||_1.
double max_block_norm1(int n, int d, const cd* sym);

/// Flat copy of a vector of d x d blocks, and back.
std::vector<cd> flatten_blocks(const std::vector<Eigen::MatrixXcd>& blocks, int d);
Eigen::MatrixXcd block_at(const cd* flat, int r, int d);

}  // namespace bladerow::detail
