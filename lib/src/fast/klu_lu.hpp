#pragma once
// Internal: KLU's sparse LU (SuiteSparse, private dependency) of one complex n x n matrix given
// in compressed sparse columns, analysed (BTF + COLAMD) and factorised once. Implemented in
// truncated_impedance.cpp beside the truncated impedance's own KLU use. Used by the reduced
// shift preconditioner (reduced_preconditioner.hpp).
#include <algorithm>
#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace bladerow::detail {

/// The blades s of an n-blade row within circular distance q of blade t, ascending (all n when
/// 2q + 1 >= n): the sparsity of one block column of a q-neighbour truncation (the truncated
/// impedance and the reduced preconditioner's Schur complement).
inline void circular_neighbours(int t, int q, int n, std::vector<int>& rows) {
  rows.clear();
  if (2 * q + 1 >= n) {
    for (int s = 0; s < n; ++s) rows.push_back(s);
    return;
  }
  for (int o = -q; o <= q; ++o) rows.push_back(((t + o) % n + n) % n);
  std::sort(rows.begin(), rows.end());
}

class KluLU {
 public:
  /// CSC: column j's entries at [ap[j], ap[j+1]) with rows ai and values `values`.
  /// SingularSystemError naming `what` when KLU finds the matrix singular or its reciprocal
  /// pivot ratio is below n eps.
  KluLU(int n, std::vector<int> ap, std::vector<int> ai,
        const std::vector<std::complex<double>>& values, const std::string& what);
  ~KluLU();
  KluLU(const KluLU&) = delete;
  KluLU& operator=(const KluLU&) = delete;

  int size() const { return n_; }
  /// x <- A^{-1} x (n values). Uses KLU workspace: not concurrently on one object.
  void solve(std::complex<double>* x) const;
  /// Non-zeros of L + U (KLU's lnz + unz).
  long long factor_nonzeros() const;

 private:
  struct State;
  int n_ = 0;
  std::unique_ptr<State> state_;
};

}  // namespace bladerow::detail
