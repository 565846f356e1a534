#pragma once
// Special functions for the independent vortex-lattice check of the cascade coefficients
// (tests only; deliberately shares no code with lib/src/aero).
#include <complex>

namespace vlm {

using cplx = std::complex<double>;

/// Exponential integral E1(z) = int_z^inf e^{-t}/t dt, principal branch, for Re z >= 0, z != 0.
/// Power series for |z| <= 2, Lentz continued fraction beyond.
cplx exp_integral_e1(cplx z);

/// e^w - 1 without cancellation for small |w|.
cplx expm1(cplx w);

/// Reduce beta to [0, 2 pi).
double reduce_phase(double beta);

/// f(z) = sum_n e^{i n beta}/(z - n) = 2 pi i e^{i beta z}/(e^{2 pi i z} - 1), beta reduced to [0,
/// 2 pi) (for beta = 0 this is the beta -> 0+ limit, pi cot(pi z) - pi i; the constant is harmless,
/// see vlm_kernel.hpp). Not for z at an integer.
cplx row_sum(cplx z, double beta);

/// f(z) - 1/z = sum_{n != 0} e^{i n beta}/(z - n), regular at z = 0, accurate near it.
cplx row_sum_regular(cplx z, double beta);

/// Theodorsen's C(k) = H1(k)/(H1(k) + i H0(k)) with H = J - iY (Hankel 2nd kind), k > 0.
cplx theodorsen(double k);

/// Sears' function, gust phase referred to mid-chord: S = (J0 - i J1) C + i J1.
cplx sears(double k);

}  // namespace vlm
