#pragma once
// How eigenvalue branches are followed from one reduced frequency to the next.
//
// At the previous accepted k the tracked branches i have eigenvalues gamma_i and mode shapes
// v_i (blade amplitudes, eq. 3, as unit vectors); at the new k the solver returns gamma'_j,
// w_j in arbitrary order. With the predicted eigenvalue g_i (linear extrapolation along k from
// the last two accepted points; the previous value on the first step),
//   d_ij = |gamma'_j - g_i|,   o_ij = |<v_i, w_j>|  (in [0, 1]),
//   cost_ij = d_ij / s_i + overlap_weight (1 - o_ij),
// s_i = the distance from g_i to its second-nearest new eigenvalue (floored at the cluster
// tolerance), and the assignment minimising the total cost is taken (Hungarian method; a
// greedy pass for very large rows). Branch i's match j is UNAMBIGUOUS when
//   d_ij <= distance_ratio * d_alt    (clearly the nearest eigenvalue), or
//   o_ij >= o_alt + overlap_margin    (clearly the most similar mode),
// where d_alt and o_alt are taken over the new eigenvalues outside j's cluster (eigenvalues
// within cluster_tolerance * max(1, |gamma'_j|) of gamma'_j are the same point to this
// tolerance: which one a branch takes does not change its eigenvalue path). If any branch is
// ambiguous the step is halved (k_grid.hpp's midpoint) and retried, down to the initial step
// / 2^max_bisections; a step that is still ambiguous there is accepted and counted.
#include <string>

namespace bladerow {

struct BranchTrackingOptions {
  double distance_ratio = 0.5;      ///< in (0, 1)
  double overlap_margin = 0.3;      ///< in (0, 1]
  double overlap_weight = 1.0;      ///< >= 0
  double cluster_tolerance = 1e-7;  ///< relative, in [0, 1e-2]
  int max_bisections = 10;          ///< in [0, 40]
  /// Rows with more tracked modes than this use greedy assignment, and eigenvector overlaps
  /// only with each branch's `candidates` nearest new eigenvalues (O(n^2) instead of O(n^3)).
  int dense_limit = 600;  ///< >= 1
  int candidates = 16;    ///< >= 1

  /// False (and a message naming the field and its range) when a field is out of range.
  bool IsValid(std::string* error) const;
  /// Throws std::invalid_argument with IsValid's message.
  void validate() const;
};

}  // namespace bladerow
