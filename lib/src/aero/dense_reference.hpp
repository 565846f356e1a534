#pragma once
// detail: the straightforward evaluation of Whitehead's coefficients, kept as the tests' twin
// of the fast path (whitehead.cpp): the full M x M system B0 - c 1 u^T assembled at each
// (k, beta), u from upstream_functional, three right-hand sides solved by a dense LU
// (cascade_pressure.hpp), the force integrals summed from the nodal pressures.
#include "bladerow/aero/whitehead.hpp"

namespace bladerow::detail {

/// Same arguments, checks and conventions as cascade_coefficients().
AeroCoefficients dense_cascade_coefficients(const CascadeGeometry& geometry, double k, double beta,
                                            double elastic_axis, const AeroOptions& options = {});

}  // namespace bladerow::detail
