#include "aero/isolated_upstream.hpp"

#include <cmath>

#include "aero/gauss_legendre.hpp"

namespace bladerow::detail {

using cdouble = std::complex<double>;

std::vector<cdouble> isolated_upstream_functional(double k, int terms) {
  const cdouble I(0.0, 1.0);
  std::vector<cdouble> U(terms, 0.0);

  // Part 1: x = -cos(phi), phi in [0, pi/2], dx = sin(phi) dphi, v_j(tau = -i phi).
  //   v_0 sin(phi) = (i (1 + cos phi) - sin phi)/2,   v_j = e^{i j phi}/2.
  {
    const int n = terms + static_cast<int>(2.0 * k) + 24;
    const QuadratureRule& gl = gauss_legendre(n);
    const double half = 0.25 * M_PI;  // map [-1,1] -> [0, pi/2]
    for (int q = 0; q < n; ++q) {
      const double phi = half * (gl.nodes[q] + 1.0);
      const double w = half * gl.weights[q];
      const double c = std::cos(phi), s = std::sin(phi);
      const cdouble e = std::exp(cdouble(0.0, -k * c)) * w;
      U[0] -= e * cdouble(-0.5 * s, 0.5 * (1.0 + c));
      const cdouble step = std::exp(cdouble(0.0, phi));
      cdouble ej = 0.5 * s * e;
      for (int j = 1; j < terms; ++j) {
        ej *= step;
        U[j] -= ej;
      }
    }
  }
  // Part 2: x = i sinh(t), dx = i cosh(t) dt, e^{ikx} = e^{-k sinh t}, tau = t - i pi/2:
  //   v_0 = i e^{-t}/(1 - i e^{-t}),   v_j = i^j e^{-j t}/2.
  {
    const double T = std::asinh(46.0 / k) + 1.0;  // e^{-k sinh T} < 1e-20
    const int panels = static_cast<int>(std::ceil(T));
    const QuadratureRule& gl = gauss_legendre(16);
    const double h = T / panels;
    for (int p = 0; p < panels; ++p) {
      for (int q = 0; q < 16; ++q) {
        const double t = h * (p + 0.5 * (gl.nodes[q] + 1.0));
        const double w = 0.5 * h * gl.weights[q];
        const double et = std::exp(-t);
        const cdouble base = I * std::cosh(t) * std::exp(-k * std::sinh(t)) * w;
        U[0] -= base * I * et / (1.0 - I * et);
        const cdouble step = I * et;
        cdouble vj = 0.5 * base;
        double magnitude = std::abs(vj);  // |vj| = |base| e^{-jt}/2, by its own recurrence
        for (int j = 1; j < terms; ++j) {
          vj *= step;
          U[j] -= vj;
          magnitude *= et;
          if (magnitude < 1e-30) break;
        }
      }
    }
  }
  return U;
}

}  // namespace bladerow::detail
