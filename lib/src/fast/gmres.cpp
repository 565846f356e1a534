#include "bladerow/fast/gmres.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bladerow {

using cd = std::complex<double>;

void GmresOptions::validate() const {
  if (restart < 1) {
    throw std::invalid_argument("GmresOptions: restart must be >= 1 (got " +
                                std::to_string(restart) + ")");
  }
  if (max_iterations < 1) {
    throw std::invalid_argument("GmresOptions: max_iterations must be >= 1 (got " +
                                std::to_string(max_iterations) + ")");
  }
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    std::ostringstream os;
    os << "GmresOptions: tolerance must satisfy 0 < tolerance < 1 (got " << tolerance << ")";
    throw std::invalid_argument(os.str());
  }
}

std::string ToString(GmresStatus status) {
  switch (status) {
    case GmresStatus::Converged:
      return "converged";
    case GmresStatus::MaxIterations:
      return "max-iterations";
    case GmresStatus::Stagnated:
      return "stagnated";
  }
  return "?";
}

std::string GmresSummary::BriefReport() const {
  std::ostringstream os;
  os << "GMRES " << ToString(status) << " after " << iterations << " iterations (" << cycles
     << " cycles), relative residual " << relative_residual;
  return os.str();
}

namespace {
// Complex Givens rotation zeroing b in (a, b): [c s; -conj(s) c] with c real.
void givens(cd a, cd b, double& c, cd& s) {
  const double na = std::abs(a), nb = std::abs(b);
  if (nb == 0.0) {
    c = 1.0;
    s = 0.0;
  } else if (na == 0.0) {
    c = 0.0;
    s = std::conj(b) / nb;
  } else {
    const double r = std::hypot(na, nb);
    c = na / r;
    s = (a / na) * std::conj(b) / r;
  }
}
}  // namespace

GmresSummary gmres(const VectorMap& apply_a, const VectorMap& apply_m_inverse,
                   const Eigen::Ref<const Eigen::VectorXcd>& b, Eigen::Ref<Eigen::VectorXcd> x,
                   const GmresOptions& options) {
  options.validate();
  const Eigen::Index n = b.size();
  if (x.size() != n) {
    throw std::invalid_argument("gmres: x has length " + std::to_string(x.size()) + ", b has " +
                                std::to_string(n));
  }
  GmresSummary summary;
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    x.setZero();
    summary.status = GmresStatus::Converged;
    return summary;
  }
  const int m = static_cast<int>(std::min<Eigen::Index>(options.restart, n));
  const double target = options.tolerance * b_norm;
  Eigen::MatrixXcd v(n, m + 1);
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(m + 1, m);
  Eigen::VectorXcd g(m + 1), w(n), z(n), r(n);
  std::vector<double> cs(static_cast<std::size_t>(m));
  std::vector<cd> sn(static_cast<std::size_t>(m));
  auto precondition = [&](const Eigen::Ref<const Eigen::VectorXcd>& in,
                          Eigen::Ref<Eigen::VectorXcd> out) {
    if (apply_m_inverse) {
      apply_m_inverse(in, out);
    } else {
      out = in;
    }
  };

  if ((x.array() == cd(0.0)).all()) {
    r = b;  // zero initial guess: no product needed
  } else {
    apply_a(x, w);
    r = b - w;
  }
  double r_norm = r.norm();
  double best = r_norm;
  int stalled = 0;
  while (r_norm > target && summary.iterations < options.max_iterations) {
    ++summary.cycles;
    v.col(0) = r / r_norm;
    g.setZero();
    g(0) = r_norm;
    int j = 0;
    for (; j < m && summary.iterations < options.max_iterations; ++j) {
      precondition(v.col(j), z);
      apply_a(z, w);
      ++summary.iterations;
      const double w_norm0 = w.norm();
      // Classical Gram-Schmidt as two matrix-vector products (memory traffic: V is read twice
      // per step instead of once per column and w re-read per column as in modified GS), with
      // the DGKS re-orthogonalisation when the norm drops below 1/sqrt(2) of its value.
      const auto basis = v.leftCols(j + 1);
      Eigen::VectorXcd coefficients = basis.adjoint() * w;
      w.noalias() -= basis * coefficients;
      double w_norm = w.norm();
      if (w_norm < 0.7071 * w_norm0) {
        const Eigen::VectorXcd again = basis.adjoint() * w;
        w.noalias() -= basis * again;
        coefficients += again;
        w_norm = w.norm();
      }
      h.col(j).head(j + 1) = coefficients;
      h(j + 1, j) = w_norm;
      for (int i = 0; i < j; ++i) {  // apply the previous rotations to column j
        const cd t = cs[i] * h(i, j) + sn[i] * h(i + 1, j);
        h(i + 1, j) = -std::conj(sn[i]) * h(i, j) + cs[i] * h(i + 1, j);
        h(i, j) = t;
      }
      givens(h(j, j), h(j + 1, j), cs[j], sn[j]);
      h(j, j) = cs[j] * h(j, j) + sn[j] * h(j + 1, j);
      h(j + 1, j) = 0.0;
      g(j + 1) = -std::conj(sn[j]) * g(j);
      g(j) = cs[j] * g(j);
      const bool breakdown = w_norm <= 1e-14 * w_norm0;
      if (!breakdown) v.col(j + 1) = w / w_norm;
      if (std::abs(g(j + 1)) <= target || breakdown) {
        ++j;
        break;
      }
    }
    // x += M^{-1} V y with H y = g (upper triangular, j x j).
    const Eigen::VectorXcd y =
        h.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(g.head(j));
    const Eigen::VectorXcd update = v.leftCols(j) * y;
    precondition(update, z);
    x += z;
    apply_a(x, w);
    r = b - w;
    r_norm = r.norm();
    // Stagnation: three cycles without a 10 % gain (the rounding floor of A's products).
    if (r_norm < 0.9 * best) {
      best = r_norm;
      stalled = 0;
    } else if (++stalled >= 3) {
      summary.status = GmresStatus::Stagnated;
      summary.relative_residual = r_norm / b_norm;
      return summary;
    }
  }
  summary.relative_residual = r_norm / b_norm;
  summary.status = r_norm <= target ? GmresStatus::Converged : GmresStatus::MaxIterations;
  return summary;
}

}  // namespace bladerow
