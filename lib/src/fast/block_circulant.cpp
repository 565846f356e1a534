#include "bladerow/fast/block_circulant.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bladerow/operators/singular_system_error.hpp"
#include "fast/block_kernels.hpp"
#include "fast/fft_engine.hpp"

namespace bladerow {

using detail::cd;

std::string ToString(FftPlanning planning) {
  return planning == FftPlanning::Measure ? "measure" : "estimate";
}

FftPlanning FftPlanningFromString(const std::string& name) {
  if (name == "estimate") return FftPlanning::Estimate;
  if (name == "measure") return FftPlanning::Measure;
  throw std::invalid_argument("unknown FFT planning '" + name +
                              "' (admissible: estimate, measure)");
}

namespace {
detail::FftRigour rigour(FftPlanning p) {
  return p == FftPlanning::Measure ? detail::FftRigour::Measure : detail::FftRigour::Estimate;
}

int check_symbol(const std::vector<Eigen::MatrixXcd>& symbol) {
  if (symbol.empty()) throw std::invalid_argument("BlockCirculant: the symbol must not be empty");
  const Eigen::Index d = symbol.front().rows();
  for (std::size_t r = 0; r < symbol.size(); ++r) {
    if (d < 1 || symbol[r].rows() != d || symbol[r].cols() != d) {
      throw std::invalid_argument("BlockCirculant: symbol block " + std::to_string(r) + " is not " +
                                  std::to_string(d) + " x " + std::to_string(d) +
                                  " (all blocks must be square, of one size >= 1)");
    }
    if (!symbol[r].allFinite()) {
      throw std::invalid_argument("BlockCirculant: symbol block " + std::to_string(r) +
                                  " is not finite");
    }
  }
  return static_cast<int>(d);
}

void check_vector(const char* where, Eigen::Index got, Eigen::Index want) {
  if (got != want) {
    throw std::invalid_argument(std::string(where) + ": vector has length " + std::to_string(got) +
                                ", expected N d = " + std::to_string(want));
  }
}
}  // namespace

BlockCirculant::BlockCirculant(const std::vector<Eigen::MatrixXcd>& symbol, FftPlanning planning)
    : n_(static_cast<int>(symbol.size())), d_(check_symbol(symbol)) {
  sym_ = detail::flatten_blocks(symbol, d_);
  fft_ =
      std::make_shared<const detail::FftEngine>(n_, d_, rigour(planning), detail::FftLayout::Split);
}

BlockCirculant::BlockCirculant(int n, int d, std::vector<cd> flat,
                               std::shared_ptr<const detail::FftEngine> fft)
    : n_(n), d_(d), sym_(std::move(flat)), fft_(std::move(fft)) {}

std::vector<Eigen::MatrixXcd> BlockCirculant::symbol() const {
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(static_cast<std::size_t>(n_));
  for (int r = 0; r < n_; ++r) out.push_back(detail::block_at(sym_.data(), r, d_));
  return out;
}

Eigen::MatrixXcd BlockCirculant::symbol_block(int r) const {
  if (r < 0 || r >= n_) {
    throw std::invalid_argument("BlockCirculant::symbol_block: r must satisfy 0 <= r < N = " +
                                std::to_string(n_));
  }
  return detail::block_at(sym_.data(), r, d_);
}

void BlockCirculant::perform_op(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                Eigen::Ref<Eigen::VectorXcd> y) const {
  apply_impl(x, y, false);
}

void BlockCirculant::perform_op_add(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                    Eigen::Ref<Eigen::VectorXcd> y) const {
  apply_impl(x, y, true);
}

void BlockCirculant::apply_impl(const Eigen::Ref<const Eigen::VectorXcd>& x,
                                Eigen::Ref<Eigen::VectorXcd> y, bool accumulate) const {
  check_vector("BlockCirculant::perform_op", x.size(), rows());
  check_vector("BlockCirculant::perform_op", y.size(), rows());
  // One work buffer per thread, kept between calls (no page faults per product at large N).
  thread_local std::vector<cd> work;
  const std::size_t size = static_cast<std::size_t>(rows());
  if (work.size() < size) work.resize(size);
  detail::deinterleave(n_, d_, x.data(), work.data());  // split layout: FFTW's fast case
  fft_->forward(work.data(), work.data());              // xhat_r = sum_s x_s e^{-i beta_r s}
  detail::multiply_blocks_split(n_, d_, sym_.data(), 1.0 / n_, work.data());  // S_r xhat_r / N
  fft_->backward(work.data(), work.data());  // sum_r yhat_r e^{+i beta_r s}
  detail::interleave(n_, d_, work.data(), y.data(), accumulate);
}

Eigen::VectorXcd BlockCirculant::apply(const Eigen::Ref<const Eigen::VectorXcd>& x) const {
  Eigen::VectorXcd y(rows());
  perform_op(x, y);
  return y;
}

BlockCirculant BlockCirculant::shifted(std::complex<double> sigma) const {
  std::vector<cd> flat = sym_;
  for (int r = 0; r < n_; ++r) {
    for (int i = 0; i < d_; ++i) flat[static_cast<std::size_t>(r) * d_ * d_ + i * d_ + i] -= sigma;
  }
  return BlockCirculant(n_, d_, std::move(flat), fft_);
}

BlockCirculant BlockCirculant::inverse() const {
  return shift_solver(0.0).inverse_operator();
}

BlockCirculantShiftSolver BlockCirculant::shift_solver(std::complex<double> sigma) const {
  return BlockCirculantShiftSolver(*this, sigma);
}

std::vector<Eigen::MatrixXcd> BlockCirculant::columns() const {
  // c_m = (1/N) sum_r S_r e^{+i beta_r m}: a backward DFT of the d^2 entry sequences.
  const detail::FftEngine engine(n_, d_ * d_);
  std::vector<cd> c(sym_.size());
  engine.backward(sym_.data(), c.data());
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(static_cast<std::size_t>(n_));
  for (int m = 0; m < n_; ++m) out.push_back(detail::block_at(c.data(), m, d_) / double(n_));
  return out;
}

Eigen::MatrixXcd BlockCirculant::to_dense() const {
  const std::vector<Eigen::MatrixXcd> c = columns();
  Eigen::MatrixXcd out(rows(), cols());
  for (int s = 0; s < n_; ++s) {
    for (int t = 0; t < n_; ++t) out.block(s * d_, t * d_, d_, d_) = c[((s - t) % n_ + n_) % n_];
  }
  return out;
}

BlockCirculantShiftSolver::BlockCirculantShiftSolver(const BlockCirculant& op,
                                                     std::complex<double> sigma)
    : sigma_(sigma), inverse_(op.n_, op.d_, std::vector<cd>(op.sym_.size()), op.fft_) {
  if (!std::isfinite(sigma.real()) || !std::isfinite(sigma.imag())) {
    throw std::invalid_argument("BlockCirculantShiftSolver: the shift sigma must be finite");
  }
  rcond_ = detail::invert_blocks(op.n_, op.d_, op.sym_.data(), sigma, inverse_.sym_.data());
  const double threshold = static_cast<double>(op.rows()) * std::numeric_limits<double>::epsilon();
  if (!(rcond_ > threshold)) {
    std::ostringstream os;
    os.precision(17);
    os << "singular system: the block-circulant operator minus sigma I is singular to working "
          "precision at sigma = "
       << sigma.real() << (sigma.imag() < 0 ? " - " : " + ") << std::abs(sigma.imag())
       << "i (reciprocal condition " << rcond_ << ")";
    throw SingularSystemError(os.str());
  }
}

Eigen::MatrixXcd BlockCirculantShiftSolver::solve(
    const Eigen::Ref<const Eigen::MatrixXcd>& b) const {
  if (b.rows() != inverse_.rows()) {
    throw std::invalid_argument("BlockCirculantShiftSolver::solve: right-hand side has " +
                                std::to_string(b.rows()) + " rows, expected " +
                                std::to_string(inverse_.rows()));
  }
  Eigen::MatrixXcd x(b.rows(), b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    const Eigen::VectorXcd bj = b.col(j);
    Eigen::VectorXcd xj(b.rows());
    inverse_.perform_op(bj, xj);
    x.col(j) = xj;
  }
  return x;
}

}  // namespace bladerow
