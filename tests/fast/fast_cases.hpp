#pragma once
// The cross-validation matrix of the fast-solver tests: N in {2, 3, 4, 5, 7, 8, 16, 56, 64,
// 97} x mistuning kind, each with a DOF model and damping chosen so that every (N, DOF,
// damped) combination of interest is covered without the full product (the suite also runs
// under ASan + UBSan). N = 97 cases are few on purpose.
#include <ostream>
#include <string>
#include <vector>

#include "fast_models.hpp"

namespace bladerow::fasttest {

struct Case {
  int n = 2;
  DofModel dof = DofModel::Coupled;
  Kind kind = Kind::Rogue;
  bool damped = true;

  std::string name() const {
    std::string d = dof == DofModel::Coupled       ? "Coupled"
                    : dof == DofModel::TorsionOnly ? "Torsion"
                                                   : "Bending";
    return "N" + std::to_string(n) + "_" + kind_name(kind) + "_" + d +
           (damped ? "_Damped" : "_Undamped");
  }
  friend std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name(); }
};

/// Every N x every kind in `kinds`; the DOF model and damping rotate with the index so that
/// each kind meets coupled and single-DOF, damped and undamped rows. N = 97 only for the
/// first two kinds.
inline std::vector<Case> case_matrix(const std::vector<Kind>& kinds) {
  const std::vector<int> sizes = {2, 3, 4, 5, 7, 8, 16, 56, 64, 97};
  const DofModel dofs[] = {DofModel::Coupled, DofModel::TorsionOnly, DofModel::Coupled,
                           DofModel::BendingOnly};
  std::vector<Case> out;
  int i = 0;
  for (int n : sizes) {
    for (std::size_t k = 0; k < kinds.size(); ++k) {
      if (n == 97 && k >= 2) continue;
      Case c;
      c.n = n;
      c.kind = kinds[k];
      c.dof = dofs[i % 4];
      c.damped = (i / 2) % 2 == 0;
      out.push_back(c);
      ++i;
    }
  }
  return out;
}

struct CaseName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return info.param.name();
  }
};

}  // namespace bladerow::fasttest
