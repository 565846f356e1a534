#pragma once
// The options of the façade's analyses (analysis.hpp): which method, how many modes, and the
// layers' own option structs for whoever needs a finer knob. In-class defaults throughout.
#include "bladerow/fast/fast_solve.hpp"
#include "bladerow/flutter/flutter_search.hpp"
#include "bladerow/method.hpp"

namespace bladerow {

struct AnalysisOptions {
  Method method = Method::Automatic;  ///< method.hpp's table
  /// solve_least_stable: modes returned, least stable first, in [1, N d].
  int count = 10;
  /// Advanced: the flutter search's options (tracking, mu_tolerance = 1e-10, refine_all,
  /// keep_locus, ...). locus.{k_min, k_max, k_points, spacing} are taken from
  /// Problem::k_range and locus.eigen from `method`: the values set here are ignored.
  FlutterOptions flutter;
  /// Advanced: the fast paths' options (Krylov tolerance, neighbours and threads, the secular
  /// and Arnoldi settings, the Woodbury reference blade). `solver` is taken from `method` and
  /// least_stable.count from `count`: the values set here are ignored.
  FastOptions fast;
};

}  // namespace bladerow
