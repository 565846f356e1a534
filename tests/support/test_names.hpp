#pragma once
// GoogleTest parameter names shared by the suites (INSTANTIATE_TEST_SUITE_P's last argument).
#include <string>
#include <tuple>

#include "bladerow/structure/dof_model.hpp"

namespace bladerow::test {

/// A DofModel as a test-name part: "coupled", "torsion_only", "bending_only".
inline std::string dof_name(DofModel dof) {
  std::string s = ToString(dof);
  for (char& c : s) c = c == '-' ? '_' : c;
  return s;
}

/// Parameter DofModel: its name.
struct DofParamName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return dof_name(info.param);
  }
};

/// Parameter (N, DofModel): "N<n>_<dof>".
struct SizeDofParamName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return "N" + std::to_string(std::get<0>(info.param)) + "_" + dof_name(std::get<1>(info.param));
  }
};

}  // namespace bladerow::test
