#include "aero/collocation_grid.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace bladerow::detail {

namespace {

CollocationGrid make_grid(int M) {
  CollocationGrid g;
  g.M = M;
  g.theta.resize(M);
  g.x.resize(M);
  for (int j = 0; j < M; ++j) {
    g.theta(j) = (j + 0.5) * M_PI / M;
    g.x(j) = -std::cos(g.theta(j));
  }
  Eigen::MatrixXd T(M, M), S(M, M);
  for (int j = 0; j < M; ++j) {
    const double th = g.theta(j);
    T(j, 0) = 1.0 + std::cos(th);
    S(j, 0) = -0.5;
    for (int l = 1; l < M; ++l) {
      T(j, l) = std::sin(l * th) * std::sin(th);
      S(j, l) = 0.5 * std::cos(l * th);
    }
  }
  g.glauert_to_nodal = T;
  g.isolated_steady = S * T.inverse();
  g.transposed_lu.compute(T.transpose());
  return g;
}

}  // namespace

const CollocationGrid& collocation_grid(int M) {
  if (M < 4 || M > 512) throw std::invalid_argument("collocation_grid: M out of range");
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<CollocationGrid>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[M];
  if (!slot) slot = std::make_unique<CollocationGrid>(make_grid(M));
  return *slot;
}

}  // namespace bladerow::detail
