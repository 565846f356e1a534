#pragma once
// detail: AllRoots' first sweep at large n by the hierarchical evaluation of
// cluster_expansion.hpp (docs/arrangement.md §2b), r = 2 active DOFs. Included by
// lib/src/arrangement/eigen_swap.cpp only.
//
// One Jacobi-order Aberth sweep over all n approximations z_i (the first-order starts): at each
// z_i the pole sums sum_j t_j, G = sum_j t_j C_j and G' = sum_j t_j^2 C_j (t_j = 1/(lambda_j -
// z_i), the four entries of C_j and the scalar 1 as five charge sets) are evaluated with the
// far field of cluster_expansion.hpp and the near field directly (the SIMD kernels of
// secular_kernels.hpp over each near leaf's slice), so each comes with a bound on its error:
// |sum - sum~| <= e_sum, |G_pq - G~_pq| <= e_pq, |G'_pq - G~'_pq| <= e'_pq. Those carry into
// p'/p = -sum + trace(S^{-1} S') (eigen_swap.hpp) by disc arithmetic on the 2 x 2 algebra:
//   S = I + dZ G, S' = -dK G + dZ G', dZ = dM - z dK:
//   |dS_pq| <= sigma_pq = sum_l |dZ_pl| e_lq,  |dS'_pq| <= sigma'_pq = |dK_p| e_pq + sum_l |dZ_pl|
//   e'_lq; a product x y of entries with errors sx, sy errs by <= |x| sy + sx |y| + sx sy; trace =
//   N / D (N, D: the adjugate's numerator and det S), errs by
//   <= (e_N + |N~/D~| e_D) / (|D~| - e_D) when |D~| > e_D (else unbounded),
// so |p'/p - f~| <= e = e_sum + that, and the Newton disc (theorem 1 of root_inclusion.hpp)
// becomes |gamma - z| <= n / (|f~| - e), exact when |f~| > e (infinite otherwise: the root is
// stepped again by the exact path). Theorem 2 adds e to its eps (InclusionWork::lpp_error).
// The repulsion sums sum_{k != i} 1/(z_i - z_k) of the Jacobi step come from the same tree
// (unit charges at the z_k, order kRepulsionOrder); they steer the step only (any step keeps the
// discs valid), so their error is not bounded.
#include <algorithm>
#include <array>
#include <complex>
#include <limits>
#include <vector>

#include "arrangement/cluster_expansion.hpp"
#include "arrangement/root_inclusion.hpp"
#include "arrangement/secular_kernels.hpp"

namespace bladerow::detail {

constexpr int kRepulsionOrder = 8;

/// p'/p at z with its error bound from bounded G, G' and sum (header; r = 2, row-major 2 x 2).
struct BoundedValue {
  std::complex<double> value;
  double error = 0.0;
};

inline BoundedValue bounded_log_derivative(
    const std::array<std::complex<double>, 4>& g, const std::array<std::complex<double>, 4>& gp,
    const std::array<double, 4>& eg, const std::array<double, 4>& egp, std::complex<double> sum,
    double esum, const std::array<std::complex<double>, 4>& dm,
    const std::array<std::complex<double>, 2>& dk, std::complex<double> z) {
  using cd = std::complex<double>;
  std::array<cd, 4> dz = dm;
  dz[0] -= z * dk[0];
  dz[3] -= z * dk[1];
  std::array<cd, 4> s{}, sp{};
  std::array<double, 4> es{}, esp{};
  for (int p = 0; p < 2; ++p) {
    for (int q = 0; q < 2; ++q) {
      const int pq = 2 * p + q;
      s[pq] = (p == q ? 1.0 : 0.0) + dz[2 * p] * g[q] + dz[2 * p + 1] * g[2 + q];
      sp[pq] = -dk[p] * g[pq] + dz[2 * p] * gp[q] + dz[2 * p + 1] * gp[2 + q];
      es[pq] = modulus(dz[2 * p]) * eg[q] + modulus(dz[2 * p + 1]) * eg[2 + q];
      esp[pq] = modulus(dk[p]) * eg[pq] + modulus(dz[2 * p]) * egp[q] +
                modulus(dz[2 * p + 1]) * egp[2 + q];
    }
  }
  const auto prod_err = [](cd x, double sx, cd y, double sy) {
    return modulus(x) * sy + sx * modulus(y) + sx * sy;
  };
  const cd den = s[0] * s[3] - s[1] * s[2];
  const double e_den = prod_err(s[0], es[0], s[3], es[3]) + prod_err(s[1], es[1], s[2], es[2]);
  const cd num = s[3] * sp[0] - s[1] * sp[2] - s[2] * sp[1] + s[0] * sp[3];
  const double e_num = prod_err(s[3], es[3], sp[0], esp[0]) + prod_err(s[1], es[1], sp[2], esp[2]) +
                       prod_err(s[2], es[2], sp[1], esp[1]) + prod_err(s[0], es[0], sp[3], esp[3]);
  BoundedValue out;
  const double a_den = modulus(den);
  if (!(a_den > e_den)) {
    out.value = -sum;
    out.error = std::numeric_limits<double>::infinity();
    return out;
  }
  const cd trace = num * std::conj(den) / (a_den * a_den);
  out.value = -sum + trace;
  out.error = esum + (e_num + modulus(trace) * e_den) / (a_den - e_den);
  return out;
}

/// The data of one r = 2 swap as eigen_swap.cpp keeps it (original pole order, padded).
struct HierarchicalInput {
  std::size_t n = 0;           // poles (= roots)
  const double* lr = nullptr;  // poles, padded to m
  const double* li = nullptr;
  const double* cr = nullptr;  // C_j entry k at k m + j
  const double* ci = nullptr;
  std::size_t m = 0;
  std::array<std::complex<double>, 4> dm{};
  std::array<std::complex<double>, 2> dk{};
  int order = 12;  // p of the pole sums' expansions
};

/// The sweep's output per root: its disc (at the start z_i), p'/p there and its error bound.
struct HierarchicalSweep {
  std::vector<InclusionDisc> discs;
  std::vector<std::complex<double>> lpp;
  std::vector<double> lpp_error;
  /// A lower bound of the squared distance from z_i to the nearest other start (near leaves
  /// exactly, admissible nodes by their gap): InclusionWork::preset_delta2.
  std::vector<double> delta2;
  int admissible_pairs = 0;
};

/// Safeguarded Aberth correction (eigen_swap.cpp's rule): Newton's `newton` with the repulsion
/// `rep`; a step beyond a quarter of |x| falls back to Newton's, then is clipped.
inline std::complex<double> aberth_correction(std::complex<double> newton, std::complex<double> rep,
                                              std::complex<double> x) {
  const double scale = std::max(1.0, modulus(x));
  const std::complex<double> den = 1.0 - newton * rep;
  const double den2 = std::norm(den);
  std::complex<double> step = newton * std::complex<double>(den.real() / den2, -den.imag() / den2);
  if (!std::isfinite(modulus(step)) || modulus(step) > 0.25 * scale) step = newton;
  if (!std::isfinite(modulus(step))) step = 1e-8 * scale;
  if (modulus(step) > 0.25 * scale) step *= 0.25 * scale / modulus(step);
  return step;
}

namespace hierarchical {

// The tree-ordered copies (padding: positions kPad, charges 0).
struct TreeArrays {
  std::vector<double> zr, zi, lr, li, cr, ci, one, zero;
};

inline TreeArrays gather(const ClusterTree& tree, const HierarchicalInput& in,
                         const std::vector<double>& zr, const std::vector<double>& zi) {
  const std::size_t size = tree.index.size();
  TreeArrays a;
  a.zr.assign(size, kPad);
  a.zi.assign(size, 0.0);
  a.lr.assign(size, kPad);
  a.li.assign(size, 0.0);
  a.cr.assign(4 * size, 0.0);
  a.ci.assign(4 * size, 0.0);
  a.one.assign(size, 0.0);
  a.zero.assign(size, 0.0);
  for (std::size_t k = 0; k < size; ++k) {
    const std::size_t j = tree.index[k];
    if (j == kNoIndex) continue;
    a.zr[k] = zr[j];
    a.zi[k] = zi[j];
    a.lr[k] = in.lr[j];
    a.li[k] = in.li[j];
    for (std::size_t e = 0; e < 4; ++e) {
      a.cr[e * size + k] = in.cr[e * in.m + j];
      a.ci[e * size + k] = in.ci[e * in.m + j];
    }
    a.one[k] = 1.0;
  }
  return a;
}

}  // namespace hierarchical

/// The sweep (header): fills the discs at the current zr, zi and moves every z_i by its
/// Jacobi-order Aberth step.
namespace hierarchical {

// A target leaf's near leaves concatenated (each slice padded already): positions, and for the
// pole sums the four C entries at e len + j; `own`: where position k of the tree lands (or
// kNoIndex).
struct NearBuffer {
  std::vector<double> xr, xi, cr, ci;
  std::size_t len = 0;
};

inline void gather_near(const ClusterTree& tree, const FarField& far, std::size_t l,
                        const double* pr, const double* pi, const double* cr, const double* ci,
                        std::size_t stride, NearBuffer& b) {
  b.len = 0;
  for (std::size_t q = far.near_begin[l]; q < far.near_begin[l + 1]; ++q) {
    const ClusterNode& s = tree.nodes[static_cast<std::size_t>(far.near[q])];
    b.len += s.end - s.begin;
  }
  b.xr.resize(b.len);
  b.xi.resize(b.len);
  if (cr != nullptr) {
    b.cr.resize(4 * b.len);
    b.ci.resize(4 * b.len);
  }
  std::size_t at = 0;
  for (std::size_t q = far.near_begin[l]; q < far.near_begin[l + 1]; ++q) {
    const ClusterNode& s = tree.nodes[static_cast<std::size_t>(far.near[q])];
    for (std::size_t k = s.begin; k < s.end; ++k, ++at) {
      b.xr[at] = pr[k];
      b.xi[at] = pi[k];
      if (cr == nullptr) continue;
      for (std::size_t e = 0; e < 4; ++e) {
        b.cr[e * b.len + at] = cr[e * stride + k];
        b.ci[e * b.len + at] = ci[e * stride + k];
      }
    }
  }
}

// Where tree position k sits in the repulsion buffer of its own leaf (its own leaf is always
// near: a node holding a target is never admissible to that target's leaf).
inline std::size_t own_slot(const ClusterTree& tree, const FarField& far, std::size_t l,
                            std::size_t k) {
  std::size_t at = 0;
  for (std::size_t q = far.near_begin[l]; q < far.near_begin[l + 1]; ++q) {
    const ClusterNode& s = tree.nodes[static_cast<std::size_t>(far.near[q])];
    if (k >= s.begin && k < s.end) return at + (k - s.begin);
    at += s.end - s.begin;
  }
  return kNoIndex;
}

}  // namespace hierarchical

inline HierarchicalSweep hierarchical_sweep(const HierarchicalInput& in, std::vector<double>& zr,
                                            std::vector<double>& zi) {
  using cd = std::complex<double>;
  const std::size_t n = in.n;
  // Leaves of n/16 points (4 .. kLeafSize): a tree of >= 4 levels, so the far field is used
  // at every n (the tests' small rows included).
  const ClusterTree tree =
      build_cluster_tree(zr.data(), zi.data(), n, std::clamp<std::size_t>(n / 16, 4, kLeafSize));
  hierarchical::TreeArrays a = hierarchical::gather(tree, in, zr, zi);
  const std::size_t size = tree.index.size();
  const NodeGeometry gz = node_geometry(tree, a.zr.data(), a.zi.data());
  const NodeGeometry gl = node_geometry(tree, a.lr.data(), a.li.data());
  std::vector<const double*> qr, qi;
  for (std::size_t e = 0; e < 4; ++e) {
    qr.push_back(a.cr.data() + e * size);
    qi.push_back(a.ci.data() + e * size);
  }
  qr.push_back(a.one.data());
  qi.push_back(a.zero.data());
  const Multipoles mp = build_multipoles(tree, gl, a.lr.data(), a.li.data(), qr, qi, in.order);
  const FarField far = far_field(tree, gl, mp, gz);
  const Multipoles mz = build_multipoles(tree, gz, a.zr.data(), a.zi.data(), {a.one.data()},
                                         {a.zero.data()}, kRepulsionOrder);
  const FarField rep = far_field(tree, gz, mz, gz);

  HierarchicalSweep out;
  out.discs.resize(n);
  out.lpp.resize(n);
  out.lpp_error.resize(n);
  out.delta2.resize(n);
  out.admissible_pairs = far.admissible_pairs;
  hierarchical::NearBuffer poles, roots;
  std::vector<double> scratch;
  const int degree = static_cast<int>(n);
  for (std::size_t l = 0; l < tree.leaves.size(); ++l) {
    const std::size_t id = static_cast<std::size_t>(tree.leaves[l]);
    const ClusterNode& leaf = tree.nodes[id];
    std::array<double, 4> eg{}, egp{};
    for (std::size_t e = 0; e < 4; ++e) {
      eg[e] = far.bound0[l * 5 + e];
      egp[e] = far.bound1[l * 5 + e];
    }
    hierarchical::gather_near(tree, far, l, a.lr.data(), a.li.data(), a.cr.data(), a.ci.data(),
                              size, poles);
    hierarchical::gather_near(tree, rep, l, a.zr.data(), a.zi.data(), nullptr, nullptr, size,
                              roots);
    scratch.resize(poles.len);
    for (std::size_t k = leaf.begin; k < leaf.end; ++k) {
      const std::size_t i = tree.index[k];
      if (i == kNoIndex) continue;
      const double xr = a.zr[k];
      const double xi = a.zi[k];
      const cd x(xr, xi);
      cd value[5], deriv[5];
      far_sums(far, l, x, gz.center[id], gz.radius[id], value, deriv);
      double ps[2], pg[8], pgp[8];
      pole_inverses(poles.xr.data(), poles.xi.data(), poles.len, xr, xi, scratch.data());
      secular_sums4(poles.xr.data(), poles.xi.data(), scratch.data(), poles.cr.data(),
                    poles.ci.data(), poles.len, poles.len, xr, xi, ps, pg, pgp);
      std::array<cd, 4> g{}, gp{};
      for (std::size_t e = 0; e < 4; ++e) {
        g[e] = value[e] + cd(pg[2 * e], pg[2 * e + 1]);
        gp[e] = deriv[e] + cd(pgp[2 * e], pgp[2 * e + 1]);
      }
      const cd sum = value[4] + cd(ps[0], ps[1]);
      const BoundedValue f =
          bounded_log_derivative(g, gp, eg, egp, sum, far.bound0[l * 5 + 4], in.dm, in.dk, x);
      out.lpp[i] = f.value;
      out.lpp_error[i] = f.error;
      const double a_f = modulus(f.value);
      out.discs[i].center = x;
      out.discs[i].radius = a_f > f.error
                                ? newton_radius(degree, f.value * ((a_f - f.error) / a_f), x)
                                : std::numeric_limits<double>::infinity();
      // The repulsion: -(far field of unit charges at the z_k) + the near leaves directly, and
      // the nearest other start (near leaves exactly, the far ones by their gap).
      cd rv[1], rd[1];
      far_sums(rep, l, x, gz.center[id], gz.radius[id], rv, rd);
      const std::size_t own = hierarchical::own_slot(tree, rep, l, k);
      if (own != kNoIndex) roots.xr[own] = kPad;
      double rs[2];
      repulsion_sum(roots.xr.data(), roots.xi.data(), roots.len, xr, xi, rs);
      out.delta2[i] = std::min(rep.gap[l] * rep.gap[l],
                               nearest2(roots.xr.data(), roots.xi.data(), roots.len, xr, xi));
      if (own != kNoIndex) roots.xr[own] = xr;
      const cd step =
          aberth_correction(std::conj(f.value) / std::norm(f.value), cd(rs[0], rs[1]) - rv[0], x);
      zr[i] = (x - step).real();
      zi[i] = (x - step).imag();
    }
  }
  return out;
}

}  // namespace bladerow::detail
