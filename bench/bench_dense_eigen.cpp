// Dense complex eigen-solvers, single thread: LAPACK (OpenBLAS serial, lib/src/linalg/)
// against Eigen 3.4's own, on the aeroelastic matrix H = K^{-1}(M + A_phys) of the benchmark
// row (bench_fast_common.hpp: Rotor-12-like, coupled, every blade mistuned) with n = N d =
// 16 .. 2048 unknowns (N = n / 2 blades).
//   BM_Eigen{Vectors,Schur}   Eigen::ComplexEigenSolver (values + right vectors),
//                             Eigen::ComplexSchur (T and U)
//   BM_Lapack{Vectors,Schur}  dense_eigen(Right) (zgeev), complex_schur (zgees)
//   BM_LapackLeftRight        dense_eigen(LeftAndRight)
// Counters: residual = max_j ||H v_j - lambda_j v_j|| / (||H||_F ||v_j||) (vectors), or
// ||U T U^H - H||_F / ||H||_F (Schur), computed after the timed loop.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>

#include "bench_fast_common.hpp"
#include "bladerow/fast/row_impedance.hpp"
#include "linalg/complex_schur.hpp"
#include "linalg/dense_eigen.hpp"
#include "linalg/dense_product.hpp"

namespace bladerow::benchfast {
namespace {

const Eigen::MatrixXcd& matrix(int n) {
  static std::map<int, Eigen::MatrixXcd> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const int blades = n / 2;
  const RowImpedance model(random_row(blades), table(blades));
  Eigen::MatrixXcd h = model.to_dense(0.0);
  for (Eigen::Index i = 0; i < h.rows(); ++i) {
    h.row(i) /= model.blade(static_cast<int>(i / 2)).stiffness(i % 2);
  }
  return cache.emplace(n, std::move(h)).first->second;
}

double vector_residual(const Eigen::MatrixXcd& h, const Eigen::VectorXcd& values,
                       const Eigen::MatrixXcd& vectors) {
  Eigen::MatrixXcd hv(h.rows(), vectors.cols());
  detail::dense_product(h, vectors, hv);
  double worst = 0.0;
  for (Eigen::Index j = 0; j < vectors.cols(); ++j) {
    worst = std::max(worst, (hv.col(j) - values(j) * vectors.col(j)).norm() /
                                (h.norm() * vectors.col(j).norm()));
  }
  return worst;
}

double schur_residual(const Eigen::MatrixXcd& h, const Eigen::MatrixXcd& t,
                      const Eigen::MatrixXcd& u) {
  Eigen::MatrixXcd ut(h.rows(), h.cols()), r = -h;
  detail::dense_product(u, t, ut);
  detail::dense_product(ut, u.adjoint(), r, 1.0, 1.0);
  return r.norm() / h.norm();
}

void BM_EigenVectors(benchmark::State& state) {
  const Eigen::MatrixXcd& h = matrix(static_cast<int>(state.range(0)));
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es;
  for (auto _ : state) {
    es.compute(h, /*computeEigenvectors=*/true);
    benchmark::DoNotOptimize(es.eigenvalues().data());
  }
  state.counters["n"] = static_cast<double>(h.rows());
  state.counters["residual"] = vector_residual(h, es.eigenvalues(), es.eigenvectors());
}

void BM_LapackVectors(benchmark::State& state) {
  const Eigen::MatrixXcd& h = matrix(static_cast<int>(state.range(0)));
  detail::DenseEigenDecomposition d;
  for (auto _ : state) {
    d = detail::dense_eigen(h, detail::EigenvectorSides::Right);
    benchmark::DoNotOptimize(d.values.data());
  }
  state.counters["n"] = static_cast<double>(h.rows());
  state.counters["residual"] = vector_residual(h, d.values, d.right);
}

void BM_LapackLeftRight(benchmark::State& state) {
  const Eigen::MatrixXcd& h = matrix(static_cast<int>(state.range(0)));
  detail::DenseEigenDecomposition d;
  for (auto _ : state) {
    d = detail::dense_eigen(h, detail::EigenvectorSides::LeftAndRight);
    benchmark::DoNotOptimize(d.values.data());
  }
  state.counters["n"] = static_cast<double>(h.rows());
  state.counters["residual"] = vector_residual(h, d.values, d.right);
  // Left vectors: w^H H = lambda w^H, i.e. H^H w = conj(lambda) w.
  state.counters["left_residual"] = vector_residual(h.adjoint(), d.values.conjugate(), d.left);
}

void BM_EigenSchur(benchmark::State& state) {
  const Eigen::MatrixXcd& h = matrix(static_cast<int>(state.range(0)));
  Eigen::ComplexSchur<Eigen::MatrixXcd> s;
  for (auto _ : state) {
    s.compute(h, /*computeU=*/true);
    benchmark::DoNotOptimize(s.matrixT().data());
  }
  state.counters["n"] = static_cast<double>(h.rows());
  state.counters["residual"] = schur_residual(h, s.matrixT(), s.matrixU());
}

void BM_LapackSchur(benchmark::State& state) {
  const Eigen::MatrixXcd& h = matrix(static_cast<int>(state.range(0)));
  detail::ComplexSchurForm s;
  for (auto _ : state) {
    s = detail::complex_schur(h);
    benchmark::DoNotOptimize(s.t.data());
  }
  state.counters["n"] = static_cast<double>(h.rows());
  state.counters["residual"] = schur_residual(h, s.t, s.u);
}

// n = 2048 costs minutes with Eigen (one iteration); run it alone with
// --benchmark_filter='/2048'.
void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {16, 56, 112, 224, 512}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_EigenVectors)->Apply(sizes);
BENCHMARK(BM_LapackVectors)->Apply(sizes);
BENCHMARK(BM_LapackLeftRight)->Apply(sizes);
BENCHMARK(BM_EigenSchur)->Apply(sizes);
BENCHMARK(BM_LapackSchur)->Apply(sizes);
BENCHMARK(BM_EigenVectors)->Arg(2048)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LapackVectors)->Arg(2048)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LapackLeftRight)->Arg(2048)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenSchur)->Arg(2048)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LapackSchur)->Arg(2048)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bladerow::benchfast

BENCHMARK_MAIN();
