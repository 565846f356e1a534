#pragma once
// detail: a hierarchical (fast-multipole-like) evaluation of Cauchy sums with rigorous
// truncation bounds, for the first AllRoots sweep at large n (docs/arrangement.md §2b).
//
// Sums: for sources x_j with charge sets q_j^s (s = 0 .. S-1) and a target z,
//   phi^s(z) = sum_j q_j^s / (x_j - z),   phi^s'(z) = sum_j q_j^s / (x_j - z)^2.
// Tree: recursive bisection of the targets at the median of the longer bounding-box side, leaves
// of <= kLeafSize (or a given smaller number of) points; source j belongs to the leaf of target j
// (the poles and the roots of a swap are paired by index), each node's source geometry (centre c,
// radius rho >= max |x_j - c|) taken from the sources themselves, its target geometry (t, rho_T)
// from the targets. Far field (source node S, target leaf T admissible: rho_S + rho_T <=
// kAdmissible |c - t|): scaled moments M_m = sum_j q_j ((x_j - c)/rho_S)^m (m <= p; exact, shifted
// up the tree by the binomial theorem) give the local expansion about t, u = (z - t)/rho_T,
//   phi(z) = sum_k Lambda_k u^k,  Lambda_k = w sum_m binom(k+m, m) (-alpha)^m beta^k M_m,
//   w = 1/(c - t), alpha = rho_S w, beta = rho_T w   (from 1/(x - z) expanded twice),
// with m and k truncated at p. With Q = sum_j |q_j| over S, R = |c - t|, D = R - rho_S,
// b = rho_T / D, a = rho_S / (R - rho_T) (both < 1 when admissible), for every z in T:
//   |phi - phi~|   <= Q [ b^{p+1} / ((1-b) D)  +  a^{p+1} / ((1-a) (R - rho_T)) ]
//   |phi' - phi~'| <= Q [ (p+1) b^p / ((1-b)^2 D^2)  +  (p+2) a^{p+1} / ((1-a)^2 (R-rho_T)^2) ]
// (the first terms: the local series' tail, |L_k| <= Q / D^{k+1}; the second: the moments
// m > p dropped, summed over every k; both geometric), plus a rounding allowance
// kExpansionRounding Q / (R - rho_S - rho_T)^{1 or 2} (not proven, like the direct path's
// floor). Near field (not admissible, leaf): a direct sum by a caller-supplied kernel over the
// leaf's contiguous, padded slice. Cost O(n p^2 S) for the far field, O(n kLeafSize) near.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

#include "arrangement/secular_kernels.hpp"

namespace bladerow::detail {

constexpr std::size_t kLeafSize = 32;
constexpr double kAdmissible = 0.75;
constexpr double kExpansionRounding = 1e-13;
constexpr int kMaxOrder = 40;  // p <= this (the expansions' scratch)
constexpr std::size_t kMaxTerms = kMaxOrder + 1;
constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

/// a b in real arithmetic (std::complex's product calls libgcc's __muldc3 for its NaN rules).
inline std::complex<double> cmul(std::complex<double> a, std::complex<double> b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

struct ClusterNode {
  std::size_t begin = 0;  // padded positions [begin, end) of the tree order
  std::size_t end = 0;
  int child[2] = {-1, -1};  // none for a leaf
  bool leaf() const { return child[0] < 0; }
};

/// The tree of a point set: positions in tree order, each leaf padded to a multiple of kLanes
/// (index kNoIndex), nodes in pre-order (a node's range holds its children's).
struct ClusterTree {
  std::vector<std::size_t> index;     // position -> original index (kNoIndex: padding)
  std::vector<std::size_t> position;  // original index -> position
  std::vector<ClusterNode> nodes;
  std::vector<int> leaves;
};

namespace cluster {

inline void build(const double* xr, const double* xi, std::vector<std::size_t>& ids, std::size_t lo,
                  std::size_t hi, std::size_t leaf_size, ClusterTree& tree) {
  const int id = static_cast<int>(tree.nodes.size());
  tree.nodes.push_back({});
  tree.nodes[static_cast<std::size_t>(id)].begin = tree.index.size();
  if (hi - lo <= leaf_size) {
    for (std::size_t k = lo; k < hi; ++k) {
      tree.position[ids[k]] = tree.index.size();
      tree.index.push_back(ids[k]);
    }
    while (tree.index.size() % kLanes != 0) tree.index.push_back(kNoIndex);
    tree.nodes[static_cast<std::size_t>(id)].end = tree.index.size();
    tree.leaves.push_back(id);
    return;
  }
  double lo_r = xr[ids[lo]], hi_r = lo_r, lo_i = xi[ids[lo]], hi_i = lo_i;
  for (std::size_t k = lo; k < hi; ++k) {
    lo_r = std::min(lo_r, xr[ids[k]]);
    hi_r = std::max(hi_r, xr[ids[k]]);
    lo_i = std::min(lo_i, xi[ids[k]]);
    hi_i = std::max(hi_i, xi[ids[k]]);
  }
  const double* key = hi_r - lo_r >= hi_i - lo_i ? xr : xi;
  const std::size_t mid = lo + (hi - lo) / 2;
  std::nth_element(ids.begin() + static_cast<std::ptrdiff_t>(lo),
                   ids.begin() + static_cast<std::ptrdiff_t>(mid),
                   ids.begin() + static_cast<std::ptrdiff_t>(hi),
                   [key](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  const int left = static_cast<int>(tree.nodes.size());
  build(xr, xi, ids, lo, mid, leaf_size, tree);
  const int right = static_cast<int>(tree.nodes.size());
  build(xr, xi, ids, mid, hi, leaf_size, tree);
  ClusterNode& node = tree.nodes[static_cast<std::size_t>(id)];
  node.child[0] = left;
  node.child[1] = right;
  node.end = tree.index.size();
}

}  // namespace cluster

/// The tree of n points (xr, xi: original order), leaves of <= leaf_size points.
inline ClusterTree build_cluster_tree(const double* xr, const double* xi, std::size_t n,
                                      std::size_t leaf_size = kLeafSize) {
  ClusterTree tree;
  tree.position.assign(n, 0);
  std::vector<std::size_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::size_t{0});
  if (n > 0) cluster::build(xr, xi, ids, 0, n, std::max<std::size_t>(leaf_size, 1), tree);
  return tree;
}

/// Centre and radius (an upper bound of the distance to every point) of each node for one point
/// set given in tree order (padding skipped); leaves from their points, parents from children.
struct NodeGeometry {
  std::vector<std::complex<double>> center;
  std::vector<double> radius;
};

inline NodeGeometry node_geometry(const ClusterTree& tree, const double* pr, const double* pi) {
  const std::size_t count = tree.nodes.size();
  NodeGeometry g;
  g.center.assign(count, 0.0);
  g.radius.assign(count, 0.0);
  std::vector<double> box(4 * count);        // lo_r, hi_r, lo_i, hi_i
  for (std::size_t id = count; id-- > 0;) {  // children come after their parent
    const ClusterNode& node = tree.nodes[id];
    double* b = &box[4 * id];
    b[0] = b[2] = std::numeric_limits<double>::infinity();
    b[1] = b[3] = -b[0];
    if (node.leaf()) {
      for (std::size_t k = node.begin; k < node.end; ++k) {
        if (tree.index[k] == kNoIndex) continue;
        b[0] = std::min(b[0], pr[k]);
        b[1] = std::max(b[1], pr[k]);
        b[2] = std::min(b[2], pi[k]);
        b[3] = std::max(b[3], pi[k]);
      }
    } else {
      for (int c : node.child) {
        const double* cb = &box[4 * static_cast<std::size_t>(c)];
        b[0] = std::min(b[0], cb[0]);
        b[1] = std::max(b[1], cb[1]);
        b[2] = std::min(b[2], cb[2]);
        b[3] = std::max(b[3], cb[3]);
      }
    }
    const std::complex<double> c(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]));
    double r = 0.0;  // squared for a leaf until the loop ends
    if (node.leaf()) {
      for (std::size_t k = node.begin; k < node.end; ++k) {
        if (tree.index[k] != kNoIndex) r = std::max(r, std::norm(std::complex(pr[k], pi[k]) - c));
      }
      r = std::sqrt(r);
    } else {
      for (int ch : node.child) {
        const std::size_t u = static_cast<std::size_t>(ch);
        r = std::max(r, std::sqrt(std::norm(g.center[u] - c)) + g.radius[u]);
      }
    }
    g.center[id] = c;
    // A radius is any upper bound: a floor keeps the scaled expansions finite.
    g.radius[id] = std::max(r * (1.0 + 1e-12), 1e-12 * std::max(1.0, std::sqrt(std::norm(c))));
  }
  return g;
}

/// Scaled multipole moments of every node for S charge sets (tree order, padding zero): entry
/// (node, s, m) at (node S + s)(p + 1) + m; q_abs(node, s) = sum |q| over the node.
struct Multipoles {
  int order = 0;
  int sets = 0;
  std::vector<std::complex<double>> moment;
  std::vector<double> q_abs;
};

inline Multipoles build_multipoles(const ClusterTree& tree, const NodeGeometry& g, const double* pr,
                                   const double* pi, const std::vector<const double*>& qr,
                                   const std::vector<const double*>& qi, int p) {
  using cd = std::complex<double>;
  const std::size_t count = tree.nodes.size();
  const std::size_t sets = qr.size();
  const std::size_t terms = static_cast<std::size_t>(p) + 1;
  Multipoles mp;
  mp.order = p;
  mp.sets = static_cast<int>(sets);
  mp.moment.assign(count * sets * terms, 0.0);
  mp.q_abs.assign(count * sets, 0.0);
  std::vector<cd> power(terms), sp(terms), a(terms);
  std::vector<double> rp(terms);
  std::vector<double> binom(terms * terms, 0.0);  // binom(k, m) at k terms + m
  for (std::size_t k = 0; k < terms; ++k) {
    binom[k * terms] = 1.0;
    for (std::size_t m = 1; m <= k; ++m) {
      binom[k * terms + m] = binom[(k - 1) * terms + m - 1] + binom[(k - 1) * terms + m];
    }
  }
  for (std::size_t id = count; id-- > 0;) {
    const ClusterNode& node = tree.nodes[id];
    cd* out = &mp.moment[id * sets * terms];
    double* qa = &mp.q_abs[id * sets];
    if (node.leaf()) {
      for (std::size_t k = node.begin; k < node.end; ++k) {
        if (tree.index[k] == kNoIndex) continue;
        const cd x = (cd(pr[k], pi[k]) - g.center[id]) / g.radius[id];
        power[0] = 1.0;
        for (std::size_t m = 1; m < terms; ++m) power[m] = cmul(power[m - 1], x);
        for (std::size_t s = 0; s < sets; ++s) {
          const cd q(qr[s][k], qi[s][k]);
          qa[s] += std::sqrt(std::norm(q));
          for (std::size_t m = 0; m < terms; ++m) out[s * terms + m] += cmul(q, power[m]);
        }
      }
      continue;
    }
    // M2M: ((x - c_p)/rho_p)^k = sum_m binom(k, m) (rho_c/rho_p)^m ((x - c_c)/rho_c)^m
    // ((c_c - c_p)/rho_p)^(k - m): exact for every k <= p.
    for (int ch : node.child) {
      const std::size_t u = static_cast<std::size_t>(ch);
      const double ratio = g.radius[u] / g.radius[id];
      const cd shift = (g.center[u] - g.center[id]) / g.radius[id];
      sp[0] = 1.0;
      rp[0] = 1.0;
      for (std::size_t m = 1; m < terms; ++m) {
        sp[m] = cmul(sp[m - 1], shift);
        rp[m] = rp[m - 1] * ratio;
      }
      const cd* in = &mp.moment[u * sets * terms];
      for (std::size_t s = 0; s < sets; ++s) {
        qa[s] += mp.q_abs[u * sets + s];
        for (std::size_t m = 0; m < terms; ++m) a[m] = rp[m] * in[s * terms + m];
        // out_k += sum_{m <= k} binom(k, m) a_m shift^(k - m), as axpys over k for each m.
        for (std::size_t m = 0; m < terms; ++m) {
          const double ar = a[m].real(), ai = a[m].imag();
          for (std::size_t k = m; k < terms; ++k) {
            const double b = binom[k * terms + m];
            const double xr = sp[k - m].real(), xi = sp[k - m].imag();
            out[s * terms + k] += cd(b * (ar * xr - ai * xi), b * (ar * xi + ai * xr));
          }
        }
      }
    }
  }
  return mp;
}

/// The far field of every target leaf: for the i-th leaf of tree.leaves, its local expansions
/// (set s, coefficient k at (i S + s)(p + 1) + k, in u = (z - t)/rho_T), their error bounds
/// bound0/bound1 (i S + s; valid for every z with |z - t| <= rho_T) and its near leaves
/// near[near_begin[i] .. near_begin[i+1]) (node ids).
struct FarField {
  int order = 0;
  int sets = 0;
  std::vector<std::complex<double>> local;
  std::vector<double> bound0, bound1;
  std::vector<int> near;
  std::vector<std::size_t> near_begin;
  /// Per leaf: min over its admissible source nodes of |c - t| - rho_S - rho_T (a lower bound
  /// of the distance from any of its targets to any far source; inf when none).
  std::vector<double> gap;
  int admissible_pairs = 0;
};

/// phi^s and phi^s' of the far field at z in the i-th leaf (t, rho_T its target geometry), by
/// Horner's rule on the local expansions; value[s], deriv[s].
inline void far_sums(const FarField& far, std::size_t i, std::complex<double> z,
                     std::complex<double> t, double rt, std::complex<double>* value,
                     std::complex<double>* deriv) {
  using cd = std::complex<double>;
  const std::size_t terms = static_cast<std::size_t>(far.order) + 1;
  const std::size_t sets = static_cast<std::size_t>(far.sets);
  const cd u = (z - t) / rt;
  const cd* l = &far.local[i * sets * terms];
  for (std::size_t s = 0; s < sets; ++s) {
    value[s] = l[s * terms + terms - 1];
    deriv[s] = 0.0;
  }
  for (std::size_t j = terms - 1; j-- > 0;) {
    for (std::size_t s = 0; s < sets; ++s) {
      deriv[s] = cmul(deriv[s], u) + value[s];
      value[s] = cmul(value[s], u) + l[s * terms + j];
    }
  }
  for (std::size_t s = 0; s < sets; ++s) deriv[s] /= rt;
}

namespace cluster {

// One admissible (source node, target leaf) pair: M2L into the leaf's local expansions and the
// truncation bounds of the header.
inline void translate(const Multipoles& mp, std::size_t src, std::complex<double> c, double rs,
                      std::complex<double> t, double rt, const std::vector<double>& binom,
                      std::complex<double>* local, double* bound0, double* bound1) {
  using cd = std::complex<double>;
  const std::size_t terms = static_cast<std::size_t>(mp.order) + 1;
  const std::size_t sets = static_cast<std::size_t>(mp.sets);
  const int p = mp.order;
  const cd w = std::conj(c - t) / std::norm(c - t);
  const cd alpha = -rs * w;
  const cd beta = rt * w;
  cd ap[kMaxTerms], bp[kMaxTerms];
  double ar[kMaxTerms], ai[kMaxTerms];
  ap[0] = 1.0;
  bp[0] = w;
  for (std::size_t m = 1; m < terms; ++m) {
    ap[m] = cmul(ap[m - 1], alpha);
    bp[m] = cmul(bp[m - 1], beta);
  }
  const double r = std::sqrt(std::norm(c - t));
  const double d = r - rs;
  const double b = rt / d;
  const double aa = rs / (r - rt);
  const double gap = r - rs - rt;
  const double tail0 = std::pow(b, p + 1) / ((1.0 - b) * d) +
                       std::pow(aa, p + 1) / ((1.0 - aa) * (r - rt)) + kExpansionRounding / gap;
  const double tail1 =
      (p + 1) * std::pow(b, p) / ((1.0 - b) * (1.0 - b) * d * d) +
      (p + 2) * std::pow(aa, p + 1) / ((1.0 - aa) * (1.0 - aa) * (r - rt) * (r - rt)) +
      kExpansionRounding / (gap * gap);
  for (std::size_t s = 0; s < sets; ++s) {
    const cd* mom = &mp.moment[(src * sets + s) * terms];
    for (std::size_t m = 0; m < terms; ++m) {
      const cd x = cmul(ap[m], mom[m]);
      ar[m] = x.real();
      ai[m] = x.imag();
    }
    // sum_m binom(k + m, m) a_m for every k at once (binom is symmetric: rows of m, a
    // vectorisable axpy over k).
    double sr[kMaxTerms] = {}, si[kMaxTerms] = {};
    for (std::size_t m = 0; m < terms; ++m) {
      const double* row = &binom[m * terms];
      for (std::size_t k = 0; k < terms; ++k) {
        sr[k] += row[k] * ar[m];
        si[k] += row[k] * ai[m];
      }
    }
    for (std::size_t k = 0; k < terms; ++k) local[s * terms + k] += cmul(bp[k], cd(sr[k], si[k]));
    const double q = mp.q_abs[src * sets + s];
    bound0[s] += q * tail0;
    bound1[s] += q * tail1;
  }
}

}  // namespace cluster

/// Far fields (sources: geometry `src`, moments `mp`; target leaves: geometry `tgt`) and near
/// lists, as in the header.
inline FarField far_field(const ClusterTree& tree, const NodeGeometry& src, const Multipoles& mp,
                          const NodeGeometry& tgt) {
  using cd = std::complex<double>;
  const std::size_t terms = static_cast<std::size_t>(mp.order) + 1;
  const std::size_t sets = static_cast<std::size_t>(mp.sets);
  FarField out;
  out.order = mp.order;
  out.sets = mp.sets;
  out.local.assign(tree.leaves.size() * sets * terms, 0.0);
  out.bound0.assign(tree.leaves.size() * sets, 0.0);
  out.bound1.assign(tree.leaves.size() * sets, 0.0);
  std::vector<double> binom(terms * terms);  // binom(k + m, m) at k terms + m
  for (std::size_t k = 0; k < terms; ++k) {
    for (std::size_t m = 0; m < terms; ++m) {
      binom[k * terms + m] =
          k == 0 || m == 0 ? 1.0 : binom[(k - 1) * terms + m] + binom[k * terms + m - 1];
    }
  }
  std::vector<int> stack;
  for (std::size_t i = 0; i < tree.leaves.size(); ++i) {
    const std::size_t lt = static_cast<std::size_t>(tree.leaves[i]);
    const cd t = tgt.center[lt];
    const double rt = tgt.radius[lt];
    cd* local = &out.local[i * sets * terms];
    double* bound0 = &out.bound0[i * sets];
    double* bound1 = &out.bound1[i * sets];
    out.near_begin.push_back(out.near.size());
    double gap = std::numeric_limits<double>::infinity();
    stack.assign(1, 0);
    while (!stack.empty()) {
      const std::size_t s = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      const ClusterNode& node = tree.nodes[s];
      const double r = std::sqrt(std::norm(src.center[s] - t));
      if (src.radius[s] + rt <= kAdmissible * r) {
        gap = std::min(gap, r - src.radius[s] - rt);
        cluster::translate(mp, s, src.center[s], src.radius[s], t, rt, binom, local, bound0,
                           bound1);
        ++out.admissible_pairs;
      } else if (node.leaf()) {
        out.near.push_back(static_cast<int>(s));
      } else {
        stack.push_back(node.child[1]);
        stack.push_back(node.child[0]);
      }
    }
    out.gap.push_back(gap);
  }
  out.near_begin.push_back(out.near.size());
  return out;
}

}  // namespace bladerow::detail
