#pragma once
// Flutter-search options the tests and benchmarks share.
#include "bladerow/flutter/flutter_search.hpp"

namespace bladerow::test {

/// A search over `points` k in [k_min, k_max] that refines the critical crossing only.
inline FlutterOptions critical_search(double k_min, double k_max, int points) {
  FlutterOptions o;
  o.locus.k_min = k_min;
  o.locus.k_max = k_max;
  o.locus.k_points = points;
  o.refine_all = false;
  return o;
}

}  // namespace bladerow::test
