#include "fast/block_kernels.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace bladerow::detail {

namespace {
bool finite(cd z) {
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}
}  // namespace

void multiply_blocks(int n, int d, const cd* sym, cd* x) {
  if (d == 1) {
    for (int r = 0; r < n; ++r) x[r] *= sym[r];
    return;
  }
  if (d == 2) {
    for (int r = 0; r < n; ++r) {
      const cd* s = sym + 4 * r;
      const cd x0 = x[2 * r], x1 = x[2 * r + 1];
      x[2 * r] = s[0] * x0 + s[1] * x1;
      x[2 * r + 1] = s[2] * x0 + s[3] * x1;
    }
    return;
  }
  std::vector<cd> tmp(static_cast<std::size_t>(d));
  for (int r = 0; r < n; ++r) {
    const cd* s = sym + static_cast<std::size_t>(r) * d * d;
    cd* xr = x + static_cast<std::size_t>(r) * d;
    for (int i = 0; i < d; ++i) {
      cd acc = 0.0;
      for (int j = 0; j < d; ++j) acc += s[i * d + j] * xr[j];
      tmp[i] = acc;
    }
    std::copy(tmp.begin(), tmp.end(), xr);
  }
}

void multiply_blocks_split(int n, int d, const cd* sym, double scale, cd* x) {
  if (d == 1) {
    for (int r = 0; r < n; ++r) x[r] *= scale * sym[r];
    return;
  }
  if (d == 2) {
    cd* x0 = x;
    cd* x1 = x + n;
    for (int r = 0; r < n; ++r) {
      const cd* s = sym + 4 * r;
      const cd a = x0[r], b = x1[r];
      x0[r] = scale * (s[0] * a + s[1] * b);
      x1[r] = scale * (s[2] * a + s[3] * b);
    }
    return;
  }
  std::vector<cd> in(static_cast<std::size_t>(d));
  for (int r = 0; r < n; ++r) {
    const cd* s = sym + static_cast<std::size_t>(r) * d * d;
    for (int j = 0; j < d; ++j) in[j] = x[static_cast<std::size_t>(j) * n + r];
    for (int i = 0; i < d; ++i) {
      cd acc = 0.0;
      for (int j = 0; j < d; ++j) acc += s[i * d + j] * in[j];
      x[static_cast<std::size_t>(i) * n + r] = scale * acc;
    }
  }
}

void deinterleave(int n, int d, const cd* in, cd* out) {
  if (d == 1) {
    std::copy(in, in + n, out);
    return;
  }
  for (int r = 0; r < n; ++r) {
    for (int i = 0; i < d; ++i)
      out[static_cast<std::size_t>(i) * n + r] = in[static_cast<std::size_t>(r) * d + i];
  }
}

void interleave(int n, int d, const cd* in, cd* out, bool accumulate) {
  if (accumulate) {
    for (int r = 0; r < n; ++r) {
      for (int i = 0; i < d; ++i)
        out[static_cast<std::size_t>(r) * d + i] += in[static_cast<std::size_t>(i) * n + r];
    }
  } else {
    for (int r = 0; r < n; ++r) {
      for (int i = 0; i < d; ++i)
        out[static_cast<std::size_t>(r) * d + i] = in[static_cast<std::size_t>(i) * n + r];
    }
  }
}

double max_block_norm1(int n, int d, const cd* sym) {
  double best = 0.0;
  for (int r = 0; r < n; ++r) {
    const cd* s = sym + static_cast<std::size_t>(r) * d * d;
    for (int j = 0; j < d; ++j) {
      double col = 0.0;
      for (int i = 0; i < d; ++i) col += std::abs(s[i * d + j]);
      best = std::max(best, col);
    }
  }
  return best;
}

double invert_blocks(int n, int d, const cd* sym, cd sigma, cd* out) {
  const double scale = max_block_norm1(n, d, sym) + std::abs(sigma);
  double worst = std::numeric_limits<double>::infinity();
  for (int r = 0; r < n; ++r) {
    const cd* s = sym + static_cast<std::size_t>(r) * d * d;
    cd* o = out + static_cast<std::size_t>(r) * d * d;
    double inv_norm = 0.0;
    if (d == 1) {
      const cd a = s[0] - sigma;
      if (a == 0.0) return 0.0;
      o[0] = 1.0 / a;
      inv_norm = std::abs(o[0]);
    } else if (d == 2) {
      const cd a = s[0] - sigma, b = s[1], c = s[2], e = s[3] - sigma;
      const cd det = a * e - b * c;
      if (det == 0.0) return 0.0;
      o[0] = e / det;
      o[1] = -b / det;
      o[2] = -c / det;
      o[3] = a / det;
      inv_norm = std::max(std::abs(o[0]) + std::abs(o[2]), std::abs(o[1]) + std::abs(o[3]));
    } else {
      Eigen::MatrixXcd m =
          Eigen::Map<const Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(s, d,
                                                                                               d);
      m.diagonal().array() -= sigma;
      const Eigen::MatrixXcd inv = m.partialPivLu().inverse();
      Eigen::Map<Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(o, d, d) = inv;
      inv_norm = inv.cwiseAbs().colwise().sum().maxCoeff();
    }
    for (int k = 0; k < d * d; ++k) {
      if (!finite(o[k])) return 0.0;
    }
    worst = std::min(worst, 1.0 / (inv_norm * scale));
  }
  return worst;
}

std::vector<cd> flatten_blocks(const std::vector<Eigen::MatrixXcd>& blocks, int d) {
  std::vector<cd> flat(blocks.size() * static_cast<std::size_t>(d) * d);
  for (std::size_t r = 0; r < blocks.size(); ++r) {
    for (int i = 0; i < d; ++i) {
      for (int j = 0; j < d; ++j) flat[r * d * d + i * d + j] = blocks[r](i, j);
    }
  }
  return flat;
}

Eigen::MatrixXcd block_at(const cd* flat, int r, int d) {
  Eigen::MatrixXcd m(d, d);
  const cd* s = flat + static_cast<std::size_t>(r) * d * d;
  for (int i = 0; i < d; ++i) {
    for (int j = 0; j < d; ++j) m(i, j) = s[i * d + j];
  }
  return m;
}

}  // namespace bladerow::detail
