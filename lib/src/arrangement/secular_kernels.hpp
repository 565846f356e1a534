#pragma once
// detail: the hot loops of the swap evaluation (arrangement/eigen_swap.hpp), one pass over the
// padded poles or roots each. Included by lib/src/arrangement/eigen_swap.cpp only (static
// functions: each function-multiversioned copy stays in that translation unit).
#include <algorithm>
#include <cstddef>
#include <cstring>

#include "aero/simd_clones.hpp"

namespace bladerow::detail {

// The pole and root arrays are kept as separate real and imaginary parts, padded to a multiple
// of kLanes with kPad: a padding pole or root at 1e150 adds 1/(1e150 - z) ~ 1e-150 to a sum of
// terms >= 1e-3 (nothing after rounding) and 0 to G, G' (its C_j are zero).
constexpr std::size_t kLanes = 4;
constexpr double kPad = 1e150;

inline std::size_t padded(std::size_t n) {
  return (n + kLanes - 1) / kLanes * kLanes;
}

// The hot loops (one pass over the m padded poles or roots each) on 4-lane vectors of GNU C's
// vector extension (GCC, Clang): kLanes independent partial sums, combined at the end (the
// compiler does not reassociate a scalar sum itself). BLADEROW_SIMD_CLONES adds a 256-bit FMA
// copy (aero/simd_clones.hpp); the baseline copy runs each vector as two SSE2 halves. Real
// arithmetic: std::complex's multiplication and division check for NaN/inf and call libgcc's
// __muldc3/__divdc3 (the poles are finite and distinct from z here).
#if defined(__GNUC__) && !defined(__clang__)
// V4 never crosses a translation unit: the note that its ABI differs without AVX is moot.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
using V4 = double __attribute__((vector_size(32)));
static_assert(sizeof(V4) == kLanes * sizeof(double));

inline V4 load4(const double* p) {
  V4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(double* p, const V4& v) {
  std::memcpy(p, &v, sizeof v);
}
inline double sum4(const V4& v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}

// 1/|lambda_j - z|^2 into inv (m doubles): the divisions of a pole pass on their own, bound by
// the divider's throughput rather than its latency.
[[maybe_unused]] BLADEROW_SIMD_CLONES static void pole_inverses(const double* __restrict lr,
                                                                const double* __restrict li,
                                                                std::size_t m, double zr, double zi,
                                                                double* __restrict inv) {
  for (std::size_t j = 0; j < m; j += kLanes) {
    const V4 dr = load4(lr + j) - zr;
    const V4 di = load4(li + j) - zi;
    store4(inv + j, 1.0 / (dr * dr + di * di));
  }
}

// Four consecutive entries of G = sum_j t_j C_j and G' = sum_j t_j^2 C_j, t_j = 1/(lambda_j - z)
// = conj(lambda_j - z) inv_j, over j < m: entry k of C_j at cr[k stride + j], ci[k stride + j]
// (k = 0 .. 3 from the given pointers); g[0..7], gp[0..7] (re, im) and sum_j t_j into sum[0..1].
[[maybe_unused]] BLADEROW_SIMD_CLONES static void secular_sums4(
    const double* __restrict lr, const double* __restrict li, const double* __restrict inv,
    const double* __restrict cr, const double* __restrict ci, std::size_t m, std::size_t stride,
    double zr, double zi, double* sum, double* g, double* gp) {
  V4 sr = {}, si = {};
  V4 a[8] = {};
  V4 b[8] = {};
  for (std::size_t j = 0; j < m; j += kLanes) {
    const V4 w = load4(inv + j);
    const V4 tr = (load4(lr + j) - zr) * w;
    const V4 ti = (zi - load4(li + j)) * w;
    const V4 ur = tr * tr - ti * ti;
    const V4 ui = 2.0 * tr * ti;
    sr += tr;
    si += ti;
    for (std::size_t k = 0; k < 4; ++k) {
      const V4 xr = load4(cr + k * stride + j);
      const V4 xi = load4(ci + k * stride + j);
      a[2 * k] += tr * xr - ti * xi;
      a[2 * k + 1] += tr * xi + ti * xr;
      b[2 * k] += ur * xr - ui * xi;
      b[2 * k + 1] += ur * xi + ui * xr;
    }
  }
  sum[0] = sum4(sr);
  sum[1] = sum4(si);
  for (int k = 0; k < 8; ++k) {
    g[k] = sum4(a[k]);
    gp[k] = sum4(b[k]);
  }
}

// sum_l 1/(x - z_l) over the m padded roots (the caller moves x's own entry to kPad).
[[maybe_unused]] BLADEROW_SIMD_CLONES static void repulsion_sum(const double* __restrict zr,
                                                                const double* __restrict zi,
                                                                std::size_t m, double xr, double xi,
                                                                double* out) {
  V4 sr = {};
  V4 si = {};
  for (std::size_t j = 0; j < m; j += kLanes) {
    const V4 dr = xr - load4(zr + j);
    const V4 di = xi - load4(zi + j);
    const V4 inv = 1.0 / (dr * dr + di * di);
    sr += dr * inv;
    si -= di * inv;
  }
  out[0] = sum4(sr);
  out[1] = sum4(si);
}

// min_k |x - c_k|^2 over the padded centres (cr, ci; the caller moves x's own entry to kPad).
[[maybe_unused]] BLADEROW_SIMD_CLONES static double nearest2(const double* __restrict cr,
                                                             const double* __restrict ci,
                                                             std::size_t m, double xr, double xi) {
  V4 best = {kPad, kPad, kPad, kPad};
  for (std::size_t j = 0; j < m; j += kLanes) {
    const V4 dr = xr - load4(cr + j);
    const V4 di = xi - load4(ci + j);
    const V4 d2 = dr * dr + di * di;
    best = d2 < best ? d2 : best;
  }
  return std::min(std::min(best[0], best[1]), std::min(best[2], best[3]));
}

}  // namespace bladerow::detail
