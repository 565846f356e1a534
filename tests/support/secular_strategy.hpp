#pragma once
// The fast all-eigenvalue solver (fast/secular_eigen.hpp: Aberth iteration on the Woodbury
// determinant) as a flutter EigenStrategy, for the tests and benchmarks: an incomplete secular
// solve throws (the search reports it) instead of passing on a partial spectrum.
#include <stdexcept>

#include "bladerow/fast/secular_eigen.hpp"
#include "bladerow/flutter/eigen_strategy.hpp"

namespace bladerow::test {

inline EigenStrategy secular_strategy() {
  return {"fast-secular", [](const BladeRow& row, const AeroTable& table) {
            SecularEigenSummary summary;
            EigenResult result = eigen_secular(row, table, {}, &summary);
            if (!summary.complete) {
              throw std::runtime_error("secular eigen-solve incomplete: " + summary.BriefReport());
            }
            return result;
          }};
}

}  // namespace bladerow::test
