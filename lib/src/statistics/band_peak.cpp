#include "bladerow/statistics/band_peak.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "bladerow/operators/singular_system_error.hpp"
#include "bladerow/solvers/complex_frequency.hpp"
#include "bladerow/solvers/forced_response.hpp"
#include "structure/validation.hpp"

namespace bladerow {

namespace {

/// Step 1: the DOF rows of u(gamma) = W q, q_j = 1 / (gamma_j - gamma).
struct ModalForm {
  Eigen::MatrixXcd w;       // N x (N d)
  Eigen::VectorXcd lambda;  // N d
  mutable Eigen::VectorXcd q, a;
  mutable int evaluations = 0;

  /// max_s |u_s| at each w[i], in blocks of 64 frequencies (one matrix product each).
  void amplitudes(const std::vector<double>& w, std::vector<double>& value,
                  std::vector<int>& blade) const {
    constexpr std::size_t kBlock = 64;
    value.resize(w.size());
    blade.resize(w.size());
    Eigen::MatrixXcd qs, as;
    for (std::size_t first = 0; first < w.size(); first += kBlock) {
      const std::size_t count = std::min(kBlock, w.size() - first);
      qs.resize(lambda.size(), static_cast<Eigen::Index>(count));
      for (std::size_t i = 0; i < count; ++i) {
        const std::complex<double> g = gamma_from_omega_ratio(w[first + i]);
        qs.col(static_cast<Eigen::Index>(i)) = (lambda.array() - g).inverse().matrix();
      }
      as.noalias() = this->w * qs;
      for (std::size_t i = 0; i < count; ++i) {
        Eigen::Index s = 0;
        value[first + i] = as.col(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff(&s);
        blade[first + i] = static_cast<int>(s);
      }
    }
    evaluations += static_cast<int>(w.size());
  }

  double amplitude(double omega, int* blade) const {
    const std::complex<double> g = gamma_from_omega_ratio(omega);
    q = (lambda.array() - g).inverse().matrix();
    a.noalias() = w * q;
    Eigen::Index s = 0;
    const double v = a.cwiseAbs().maxCoeff(&s);
    if (blade) *blade = static_cast<int>(s);
    ++evaluations;
    return v;
  }
};

ModalForm modal_form(const RowSpectrum& sp, const WakeExcitation& e, ResponseDof dof) {
  const int n = sp.system.blades;
  const int d = dofs_per_blade(sp.system.dof);
  if (sp.vectors.size() == 0) {
    throw std::invalid_argument("band_peak: the spectrum has no eigenvectors (vectors = false)");
  }
  const Eigen::VectorXcd c = sp.modal_wake.col(e.engine_order) * e.amplitude;
  // Row of the DOF in blade s's block: Coupled (h, alpha), single-DOF rows one entry.
  const int offset = (sp.system.dof == DofModel::Coupled && dof == ResponseDof::Torsion) ? 1 : 0;
  ModalForm m;
  m.w.resize(n, sp.vectors.cols());
  for (int s = 0; s < n; ++s) m.w.row(s) = sp.vectors.row(s * d + offset);
  m.w = m.w * c.asDiagonal();
  m.lambda = sp.gamma;
  return m;
}

/// Step 4: ||(H - gamma I) u - wake|| / (||H - gamma I||_F ||u|| + ||wake||), u modal.
double modal_residual(const RowSpectrum& sp, const WakeExcitation& e, double omega) {
  const std::complex<double> g = gamma_from_omega_ratio(omega);
  const Eigen::VectorXcd rhs = sp.system.wake_rhs.col(e.engine_order) * e.amplitude;
  const Eigen::VectorXcd q = (sp.gamma.array() - g).inverse().matrix();
  const Eigen::VectorXcd u =
      sp.vectors * (sp.modal_wake.col(e.engine_order).cwiseProduct(q) * e.amplitude);
  const Eigen::MatrixXcd& h = sp.system.op.dense();
  const Eigen::VectorXcd r = h * u - g * u - rhs;
  Eigen::MatrixXcd shifted = h;
  shifted.diagonal().array() -= g;
  return r.norm() / (shifted.norm() * u.norm() + rhs.norm());
}

std::vector<double> grid(const FrequencyBand& band, const RowSpectrum& sp, bool refine) {
  std::vector<double> w = band.ratios();
  if (refine) {
    for (Eigen::Index j = 0; j < sp.gamma.size(); ++j) {
      const ComplexFrequency f = frequency_from_gamma(sp.gamma(j));
      const double width = std::max(std::abs(f.mu_bar), 1e-9 * f.nu_bar);
      for (const double t : {0.0, -0.5, 0.5, -2.0, 2.0}) {
        const double x = f.nu_bar + t * width;
        if (x > band.omega_min && x < band.omega_max) w.push_back(x);
      }
    }
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

struct Point {
  double omega = 0.0, amplitude = -1.0;
  int blade = 0;
};

Point golden_section(const ModalForm& m, double a, double b, double tolerance) {
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - golden * (b - a), d = a + golden * (b - a);
  Point pc{c, 0.0, 0}, pd{d, 0.0, 0};
  pc.amplitude = m.amplitude(c, &pc.blade);
  pd.amplitude = m.amplitude(d, &pd.blade);
  for (int step = 0; step < 200 && b - a > tolerance * b; ++step) {
    if (pc.amplitude >= pd.amplitude) {
      b = d;
      d = c;
      pd = pc;
      c = b - golden * (b - a);
      pc.omega = c;
      pc.amplitude = m.amplitude(c, &pc.blade);
    } else {
      a = c;
      c = d;
      pc = pd;
      d = a + golden * (b - a);
      pd.omega = d;
      pd.amplitude = m.amplitude(d, &pd.blade);
    }
  }
  return pc.amplitude >= pd.amplitude ? pc : pd;
}

}  // namespace

void BandPeakOptions::validate() const {
  if (refined_candidates < 0) {
    throw std::invalid_argument("BandPeakOptions: refined_candidates must be >= 0 (got " +
                                std::to_string(refined_candidates) + ")");
  }
  detail::require_positive("BandPeakOptions: ", "tolerance", tolerance);
}

ResponseDof amplitude_dof(DofModel dof) {
  return dof == DofModel::BendingOnly ? ResponseDof::Bending : ResponseDof::Torsion;
}

BandPeak band_peak(const RowSpectrum& sp, const WakeExcitation& e, const FrequencyBand& band,
                   const BandPeakOptions& options) {
  options.validate();
  if (e.engine_order < 0 || e.engine_order >= sp.system.blades) {
    throw std::invalid_argument("band_peak: engine order must be in [0, " +
                                std::to_string(sp.system.blades) + ") (got " +
                                std::to_string(e.engine_order) + ")");
  }
  const ResponseDof dof = amplitude_dof(sp.system.dof);
  const ModalForm m = modal_form(sp, e, dof);
  const std::vector<double> w = grid(band, sp, options.refine_resonances);
  std::vector<double> values;
  std::vector<int> blades;
  m.amplitudes(w, values, blades);
  std::vector<Point> curve(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) curve[i] = Point{w[i], values[i], blades[i]};
  std::vector<std::size_t> maxima;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const bool left = i == 0 || curve[i].amplitude >= curve[i - 1].amplitude;
    const bool right = i + 1 == curve.size() || curve[i].amplitude >= curve[i + 1].amplitude;
    if (left && right) maxima.push_back(i);
  }
  if (maxima.empty()) {  // every comparison failed: NaN amplitudes
    throw SingularSystemError(
        "band_peak: the modal response is not finite on the grid (an undamped resonance)");
  }
  // Largest first; ties by frequency, so the order never depends on the sort's stability.
  std::sort(maxima.begin(), maxima.end(), [&](std::size_t a, std::size_t b) {
    return curve[a].amplitude != curve[b].amplitude ? curve[a].amplitude > curve[b].amplitude
                                                    : a < b;
  });
  if (options.refined_candidates > 0 &&
      maxima.size() > static_cast<std::size_t>(options.refined_candidates)) {
    maxima.resize(static_cast<std::size_t>(options.refined_candidates));
  }
  Point best = curve[maxima.front()];
  for (const std::size_t i : maxima) {
    const double a = w[i == 0 ? 0 : i - 1];
    const double b = w[std::min(i + 1, w.size() - 1)];
    if (!(b > a)) continue;
    const Point p = golden_section(m, a, b, options.tolerance);
    if (p.amplitude > best.amplitude) best = p;
  }
  BandPeak out;
  out.engine_order = e.engine_order;
  out.dof = dof;
  out.omega_ratio = best.omega;
  out.amplitude = best.amplitude;
  out.blade = best.blade;
  out.evaluations = m.evaluations;
  out.residual = modal_residual(sp, e, best.omega);
  out.modal_difference = std::numeric_limits<double>::quiet_NaN();
  if (options.dense_check) {
    const ForcedResponse direct = solve_response(sp.system, e, best.omega);
    Eigen::Index s = 0;
    out.amplitude = direct.blades.col(dof == ResponseDof::Bending ? 0 : 1).cwiseAbs().maxCoeff(&s);
    out.blade = static_cast<int>(s);
    out.modal_difference = std::abs(best.amplitude - out.amplitude) / out.amplitude;
  }
  return out;
}

}  // namespace bladerow
