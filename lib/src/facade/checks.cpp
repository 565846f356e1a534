#include "facade/checks.hpp"

#include <cmath>

namespace bladerow::detail {

void require_k(double k) {
  if (!(k > 0.0) || !std::isfinite(k)) {
    throw std::invalid_argument("k (reduced frequency omega b / V) must be > 0 and finite (is " +
                                number(k) + ")");
  }
}

void require_serves(Method method, AnalysisKind analysis) {
  if (!serves(method, analysis)) {
    throw std::invalid_argument("options.method '" + ToString(method) + "' does not serve the " +
                                ToString(analysis) + " analysis (method.hpp's table)");
  }
}

}  // namespace bladerow::detail
