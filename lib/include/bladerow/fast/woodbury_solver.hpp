#pragma once
// Forced response of a row with m mistuned blades (m << N) by the Woodbury identity on the
// FFT-inverted tuned part: exact, O(N log N + m^3) per frequency.
//
// With Z(gamma) = T(gamma) + P dZ(gamma) P^T (mistuned_set.hpp: T the tuned row of reference
// blades, block-circulant; P selects the m mistuned blades; dZ block-diagonal, m d x m d), the
// form that never inverts dZ (dZ may be singular, e.g. only frequencies mistuned):
//   Z^{-1} f = T^{-1} f - T^{-1} P (I + dZ G)^{-1} dZ P^T T^{-1} f,   G = P^T T^{-1} P,
// (push-through form of the Sherman-Morrison-Woodbury identity; det Z = det T det(I + dZ G)).
// T^{-1} acts per r on the symbol (tuned_symbol.hpp); G's blocks are the Green's-function
// blocks g_{s_i - s_j} of T^{-1} (one FFT of the inverted symbol); T^{-1} f for the wake of
// engine order R is the pure wave R (O(N)); the correction T^{-1} P w is written directly from
// the g_m (O(N m d^2)) or by FFT when m is large.
//
// Requires a common elastic axis (every blade and the reference): otherwise the aerodynamic
// matrix itself is mistuned, is no longer a low-rank correction of a circulant, and the
// constructor throws std::invalid_argument (use the Krylov or dense solver).
// SingularSystemError: T(gamma) singular (undamped tuned resonance: the identity needs
// T^{-1}) or I + dZ G singular (Z itself singular: an undamped mistuned resonance).
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <optional>
#include <vector>

#include "bladerow/fast/row_impedance.hpp"
#include "bladerow/fast/tuned_symbol.hpp"
#include "bladerow/solvers/forced_response.hpp"

namespace bladerow {

namespace detail {
struct GreenPlans;
class WaveTransform;
}  // namespace detail

struct WoodburyOptions {
  /// The tuned reference blade; unset: most_common_blade(row) (mistuned_set.hpp).
  std::optional<BladeProperties> reference;
};

class WoodburySolver {
 public:
  WoodburySolver(const BladeRow& row, const AeroTable& table, const WoodburyOptions& options = {});

  /// m and the mistuned blade indices (ascending): the blades whose M_s or K_s (kept DOFs)
  /// differ from the reference's (a TorsionOnly row with only omega_h mistuned has m = 0).
  int mistuned_count() const { return static_cast<int>(set_.size()); }
  const std::vector<int>& mistuned() const { return set_; }
  /// M_s - M_0 and diag(K_s - K_0) of the i-th mistuned blade.
  const Eigen::MatrixXcd& mass_deviation(int i) const {
    return d_mass_[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXcd& stiffness_deviation(int i) const {
    return d_stiffness_[static_cast<std::size_t>(i)];
  }
  const RowImpedance& model() const { return model_; }
  const TunedSymbol& tuned() const { return tuned_; }

  /// X = Z(gamma)^{-1} f for any f (N d values).
  Eigen::VectorXcd solve(std::complex<double> gamma,
                         const Eigen::Ref<const Eigen::VectorXcd>& f) const;
  /// Z X = -F_wake at omega/omega0 = omega_ratio (forced_response.hpp's result).
  ForcedResponse response(const WakeExcitation& excitation, double omega_ratio) const;
  /// The same for every ratio (one setup; O(N log N + m^3) per frequency).
  std::vector<ForcedResponse> sweep(const WakeExcitation& excitation,
                                    const std::vector<double>& omega_ratios) const;

 private:
  Eigen::VectorXcd solve_impl(std::complex<double> gamma, const Eigen::VectorXcd* f,
                              const WakeExcitation* wake) const;

  RowImpedance model_;
  TunedSymbol tuned_;
  std::shared_ptr<const detail::GreenPlans> plans_;
  std::shared_ptr<const detail::WaveTransform> waves_;
  std::vector<int> set_;
  std::vector<Eigen::MatrixXcd> d_mass_;       // M_s - M_0, s in set
  std::vector<Eigen::VectorXcd> d_stiffness_;  // diag(K_s - K_0), s in set
};

}  // namespace bladerow
