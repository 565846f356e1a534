#pragma once
// Shared inputs of the fast-solver benchmarks (bench_fast_*.cpp): a Rotor-12-like coupled row
// (Kaza & Kielb table 1: mu = 258.5, r_alpha = 0.5774 at a = 0, x_alpha = 0, omega_h/omega_alpha
// = 0.357, s/c = 0.534, stagger 55.6 deg in the aerodynamics' convention, k = 1.2), structural
// damping zeta = 0.002, every blade randomly mistuned with sigma = 1 % on omega_alpha (seeded),
// or m rogue blades.
//
// Aerodynamic tables: Whitehead's cascade theory (cascade_coefficients_all) for N <= 4096.
// Beyond, the table is the Fourier (band-limited) extension of the N = 4096 one: its
// influence blocks c_m, |m| < 2048, are kept, the rest set to zero, and A_r = sum_m c_m
// e^{-i beta_r m} at the larger N (likewise the wake coefficients AD_r); A(beta) is smooth, so
// this is trigonometric interpolation of the theory's A(beta), and it keeps the benchmark
// input of the 2^20-blade row affordable (the theory itself costs ~0.1 ms per r).
// Tables are cached per N for the whole run.
#include <cmath>
#include <complex>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "bladerow/aero/whitehead.hpp"
#include "bladerow/fast/block_circulant.hpp"
#include "bladerow/solvers/aero_table.hpp"
#include "bladerow/structure/blade_row.hpp"
#include "bladerow/structure/mistuning.hpp"
#include "support/rotor12.hpp"

namespace bladerow::benchfast {

inline constexpr double kReducedFrequency = 1.2;

namespace r12 = test::rotor12;

/// Rotor 12's blade (support/rotor12.hpp) with zeta_h = zeta_alpha = 0.002.
inline BladeProperties rotor12_blade() {
  return r12::blade(0.0, r12::kOmegaHRatio, 0.002);
}

inline AeroTable whitehead_table(int n) {
  AeroTable t;
  t.elastic_axis = 0.0;
  t.per_r = cascade_coefficients_all(r12::geometry(), kReducedFrequency, n, 0.0);
  return t;
}

/// Band-limited extension of `base` (N0 entries) to n > N0 entries.
inline AeroTable extend_table(const AeroTable& base, int n) {
  const int n0 = base.size();
  std::vector<Eigen::MatrixXcd> symbol;
  for (const auto& c : base.per_r) {
    Eigen::MatrixXcd s(2, 3);  // motion (2x2) and wake (2x1) side by side, one 2x3 "block"
    s << c.motion, c.wake;
    symbol.push_back(s);
  }
  // Influence blocks c_m = (1/N0) sum_r S_r e^{+i beta_r m}, by a direct sum (once).
  std::vector<Eigen::MatrixXcd> col(static_cast<std::size_t>(n0), Eigen::MatrixXcd::Zero(2, 3));
  {
    // Use BlockCirculant's FFT on each of the 6 scalar sequences (1x1 symbols).
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 3; ++j) {
        std::vector<Eigen::MatrixXcd> seq;
        for (int r = 0; r < n0; ++r)
          seq.push_back(Eigen::MatrixXcd::Constant(1, 1, symbol[r](i, j)));
        const std::vector<Eigen::MatrixXcd> c = BlockCirculant(seq).columns();
        for (int m = 0; m < n0; ++m) col[m](i, j) = c[m](0, 0);
      }
    }
  }
  // Extended influence sequence, then A_r at N = n by the forward DFT (again via columns():
  // sum_m c_m e^{-i beta_r m} = N * (inverse DFT of c at -r)).
  AeroTable out;
  out.elastic_axis = base.elastic_axis;
  out.per_r.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) {
      std::vector<Eigen::MatrixXcd> seq(static_cast<std::size_t>(n), Eigen::MatrixXcd::Zero(1, 1));
      for (int m = -n0 / 2 + 1; m < n0 / 2; ++m) {
        seq[static_cast<std::size_t>((m + n) % n)](0, 0) =
            col[static_cast<std::size_t>((m + n0) % n0)](i, j);
      }
      // A_r = sum_m c_m e^{-i beta_r m}: the symbol of the circulant whose columns are c_m is
      // exactly this, obtained as columns() of the conjugate-reversed trick: here directly by
      // the identity  sum_m c_m e^{-i beta_r m} = n * colinv_{-r},  colinv = columns of c.
      const std::vector<Eigen::MatrixXcd> inv = BlockCirculant(seq).columns();
      for (int r = 0; r < n; ++r) {
        const std::complex<double> v = inv[static_cast<std::size_t>((n - r) % n)](0, 0) * double(n);
        if (j < 2) {
          out.per_r[r].motion(i, j) = v;
        } else {
          out.per_r[r].wake(i) = v;
        }
      }
    }
  }
  return out;
}

inline const AeroTable& table(int n) {
  static std::recursive_mutex mutex;  // table(n) calls table(4096)
  static std::map<int, std::shared_ptr<AeroTable>> cache;
  std::lock_guard<std::recursive_mutex> lock(mutex);
  auto it = cache.find(n);
  if (it != cache.end()) return *it->second;
  std::shared_ptr<AeroTable> t;
  if (n <= 4096) {
    t = std::make_shared<AeroTable>(whitehead_table(n));
  } else {
    t = std::make_shared<AeroTable>(extend_table(table(4096), n));
  }
  return *cache.emplace(n, t).first->second;
}

/// Every blade mistuned: sigma = 1 % on omega_alpha, seed 2024.
inline BladeRow random_row(int n) {
  MistuningSpec spec;
  spec.kind = MistuningKind::RandomNormal;
  spec.field = BladeField::OmegaAlpha;
  spec.level = 0.01;
  spec.seed = 2024;
  return apply_mistuning(make_tuned_row(n, rotor12_blade(), DofModel::Coupled), spec);
}

/// m rogue blades spread over the row, omega_alpha +2 % (m = 1: blade 0).
inline BladeRow rogue_row(int n, int m) {
  BladeRow row = make_tuned_row(n, rotor12_blade(), DofModel::Coupled);
  for (int j = 0; j < m; ++j) {
    row.blades[static_cast<std::size_t>(static_cast<long long>(j) * n / m)].omega_alpha *= 1.02;
  }
  row.omega0 = 1.0;
  return row;
}

}  // namespace bladerow::benchfast
