#include "bladerow/aero/aero_interpolant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "aero/cascade_phase.hpp"
#include "aero/resolution.hpp"
#include "aero/upstream_rule.hpp"
#include "bladerow/aero/admissible_domain.hpp"

namespace bladerow {

namespace {

using detail::cdouble;

constexpr int kFirstDegree = 16;         // Lobatto nodes 17, 33, 65 per panel
constexpr int kMaxDegree = 64;           // beyond: halve the panel
constexpr double kMinPanelWidth = 1e-6;  // in ln k: no halving below
constexpr int kReals = 12;               // real numbers per r: 6 complex coefficients

[[noreturn]] void invalid(const std::string& what) {
  throw std::invalid_argument(what);
}

std::string to_string(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The functions g(t) = k^2 l(k), k = e^t, for every r on one fixed discretisation: the modes
// of k_max, one near-upstream rule for the range, one CascadePhase per beta_r.
class RowSampler {
 public:
  RowSampler(const CascadeGeometry& geometry, int blades, double elastic_axis, double k_min,
             double k_max, const AeroOptions& aero)
      : axis_(elastic_axis),
        grid_(detail::collocation_grid(
            detail::resolve_terms(aero, 2.0 * geometry.gap_chord, geometry.stagger, k_max))),
        rule_(detail::upstream_rule(2.0 * geometry.gap_chord, geometry.stagger, k_min, k_max)),
        phases_(
            detail::row_phases(grid_, 2.0 * geometry.gap_chord, geometry.stagger, blades, rule_)) {}

  Eigen::RowVectorXd operator()(double t) const {
    const double k = std::exp(t);
    const detail::FrequencyTerms terms(grid_, rule_, k);
    Eigen::RowVectorXd g(kReals * phases_.size());
    for (std::size_t r = 0; r < phases_.size(); ++r) {
      const AeroCoefficients c =
          detail::coefficients_from_forces(phases_[r].forces(terms), k, axis_);
      const cdouble v[6] = {c.motion(0, 0), c.motion(0, 1), c.motion(1, 0),
                            c.motion(1, 1), c.wake(0),      c.wake(1)};
      for (int i = 0; i < 6; ++i) {
        g(kReals * r + 2 * i) = k * k * v[i].real();
        g(kReals * r + 2 * i + 1) = k * k * v[i].imag();
      }
    }
    return g;
  }

 private:
  double axis_;
  const detail::CollocationGrid& grid_;
  detail::UpstreamRule rule_;
  std::vector<detail::CascadePhase> phases_;
};

// Chebyshev coefficients c_j (p = sum_j c_j T_j) of the degree-n interpolant through values at
// tau_i = cos(pi i / n), i = 0 .. n (rows of F): the DCT-I
//   c_j = (2/n) sum_i'' F_i cos(pi i j / n),  c_0 and c_n halved ('' halves i = 0 and n).
Eigen::MatrixXd chebyshev_coefficients(const Eigen::MatrixXd& F) {
  const int n = static_cast<int>(F.rows()) - 1;
  Eigen::MatrixXd C(n + 1, n + 1);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const int m = (i * j) % (2 * n);  // cos(pi m / n), argument reduced exactly
      double w = std::cos(M_PI * m / n) * 2.0 / n;
      if (i == 0 || i == n) w *= 0.5;
      if (j == 0 || j == n) w *= 0.5;
      C(j, i) = w;
    }
  }
  return C * F;
}

// Lobatto node i of n on [t0, t1], symmetric and exact at the ends and the middle:
// tau = sin(pi (n - 2i) / (2n)) = cos(pi i / n).
double lobatto_node(double t0, double t1, int n, int i) {
  if (i == 0) return t1;
  if (i == n) return t0;
  const double tau = std::sin(M_PI * (n - 2 * i) / (2.0 * n));
  return 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * tau;
}

// Largest, over r, of (sum of the last max(3, n/8) coefficient magnitudes, largest of r's 12
// functions) / (r's smallest table magnitude on the nodes).
double panel_estimate(const Eigen::MatrixXd& coefficients, const Eigen::MatrixXd& values,
                      int blades) {
  const int n = static_cast<int>(coefficients.rows()) - 1;
  const int tail = std::max(3, n / 8);
  double worst = 0.0;
  for (int r = 0; r < blades; ++r) {
    double sum = 0.0;
    for (int j = n - tail + 1; j <= n; ++j) {
      sum += coefficients.row(j).segment(kReals * r, kReals).cwiseAbs().maxCoeff();
    }
    double scale = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) {
      double magnitude = 0.0;
      for (int c = 0; c < 6; ++c) {
        magnitude = std::max(magnitude, std::hypot(values(i, kReals * r + 2 * c),
                                                   values(i, kReals * r + 2 * c + 1)));
      }
      scale = std::min(scale, magnitude);
    }
    worst = std::max(worst, scale > 0.0 ? sum / scale : std::numeric_limits<double>::infinity());
  }
  return worst;
}

}  // namespace

void AeroInterpolantOptions::validate() const {
  if (!(tolerance >= 1e-13 && tolerance <= 1e-2)) {
    invalid("AeroInterpolantOptions.tolerance must be in [1e-13, 1e-2] (got " +
            to_string(tolerance) + ")");
  }
  if (max_nodes < kFirstDegree + 1) {
    invalid("AeroInterpolantOptions.max_nodes must be >= " + std::to_string(kFirstDegree + 1) +
            " (got " + std::to_string(max_nodes) + ")");
  }
}

AeroInterpolant::AeroInterpolant(const CascadeGeometry& geometry, int blades, double elastic_axis,
                                 double k_min, double k_max, const AeroOptions& aero,
                                 const AeroInterpolantOptions& options)
    : blades_(blades), elastic_axis_(elastic_axis), k_min_(k_min), k_max_(k_max) {
  options.validate();
  if (blades < 1) invalid("blades (N) must be >= 1 (got " + std::to_string(blades) + ")");
  if (!std::isfinite(k_min) || !(k_min > 0.0)) {
    invalid("k_min must be finite and > 0 (got " + to_string(k_min) + ")");
  }
  if (!std::isfinite(k_max) || !(k_max > k_min)) {
    invalid("k_max must be finite and > k_min (got k_min = " + to_string(k_min) +
            ", k_max = " + to_string(k_max) + ")");
  }
  require_domain(check_blades_domain(blades));
  detail::check_cascade_input(geometry, k_min, 0.0, elastic_axis, aero, k_max);

  const RowSampler sample(geometry, blades, elastic_axis, k_min, k_max, aero);
  std::map<double, Eigen::RowVectorXd> memo;  // node values shared by neighbouring panels
  auto value_at = [&](double t) -> const Eigen::RowVectorXd& {
    auto found = memo.find(t);
    if (found == memo.end()) {
      found = memo.emplace(t, sample(t)).first;
      ++nodes_;
    }
    return found->second;
  };

  converged_ = true;
  // Panels left to right; each refined by doubling, halved when the degree would pass
  // kMaxDegree (or accepted unconverged when the budget is spent).
  std::vector<std::pair<double, double>> todo = {{std::log(k_min), std::log(k_max)}};
  while (!todo.empty()) {
    const auto [t0, t1] = todo.back();
    todo.pop_back();
    int n = kFirstDegree;
    Eigen::MatrixXd F(n + 1, kReals * blades);
    for (int i = 0; i <= n; ++i) F.row(i) = value_at(lobatto_node(t0, t1, n, i));
    for (;;) {
      Eigen::MatrixXd c = chebyshev_coefficients(F);
      const double estimate = panel_estimate(c, F, blades);
      // Doubling adds n nodes; halving costs two new panels of kFirstDegree + 1 (3 shared).
      const bool can_refine = n < kMaxDegree ? nodes_ + n <= options.max_nodes
                                             : nodes_ + 2 * kFirstDegree - 1 <= options.max_nodes &&
                                                   t1 - t0 >= kMinPanelWidth;
      if (estimate <= options.tolerance || !can_refine) {
        if (estimate > options.tolerance) converged_ = false;
        error_estimate_ = std::max(error_estimate_, estimate);
        panels_.push_back(Panel{t0, t1, std::move(c)});
        break;
      }
      if (n >= kMaxDegree) {
        const double tm = 0.5 * (t0 + t1);
        todo.emplace_back(tm, t1);  // popped after (t0, tm): panels stay sorted
        todo.emplace_back(t0, tm);
        break;
      }
      Eigen::MatrixXd G(2 * n + 1, F.cols());
      for (int i = 0; i <= 2 * n; ++i) {
        G.row(i) = i % 2 == 0 ? Eigen::RowVectorXd(F.row(i / 2))
                              : value_at(lobatto_node(t0, t1, 2 * n, i));
      }
      F.swap(G);
      n *= 2;
    }
  }
}

int AeroInterpolant::max_degree() const {
  int d = 0;
  for (const Panel& p : panels_) d = std::max(d, static_cast<int>(p.coefficients.rows()) - 1);
  return d;
}

const AeroInterpolant::Panel& AeroInterpolant::panel_at(double k, const char* caller) const {
  if (!(k >= k_min_ && k <= k_max_)) {
    std::ostringstream os;
    os << "AeroInterpolant::" << caller << ": k must be in [k_min, k_max] = [" << k_min_ << ", "
       << k_max_ << "] (got " << k << ")";
    throw std::invalid_argument(os.str());
  }
  const double t = std::log(k);
  auto it = std::lower_bound(panels_.begin(), panels_.end(), t,
                             [](const Panel& p, double v) { return p.t1 < v; });
  if (it == panels_.end()) --it;
  return *it;
}

AeroTable AeroInterpolant::make_table(const Eigen::RowVectorXd& values) const {
  AeroTable table;
  table.elastic_axis = elastic_axis_;
  table.per_r.resize(blades_);
  for (int r = 0; r < blades_; ++r) {
    auto v = [&](int i) {
      return cdouble(values(kReals * r + 2 * i), values(kReals * r + 2 * i + 1));
    };
    AeroCoefficients& c = table.per_r[r];
    c.motion << v(0), v(1), v(2), v(3);
    c.wake << v(4), v(5);
  }
  return table;
}

namespace {

double panel_tau(double t, double t0, double t1) {
  return std::clamp((2.0 * t - t0 - t1) / (t1 - t0), -1.0, 1.0);
}

}  // namespace

AeroTable AeroInterpolant::table(double k) const {
  const Panel& p = panel_at(k, "table");
  const double tau = panel_tau(std::log(k), p.t0, p.t1);
  const int n = static_cast<int>(p.coefficients.rows());
  Eigen::RowVectorXd T(n);
  T(0) = 1.0;
  if (n > 1) T(1) = tau;
  for (int j = 2; j < n; ++j) T(j) = 2.0 * tau * T(j - 1) - T(j - 2);
  // l = g / k^2.
  return make_table((T * p.coefficients) / (k * k));
}

AeroTable AeroInterpolant::derivative(double k) const {
  const Panel& p = panel_at(k, "derivative");
  const double tau = panel_tau(std::log(k), p.t0, p.t1);
  const int n = static_cast<int>(p.coefficients.rows());
  // T_j and T_j' by the recurrence T_{j+1} = 2 tau T_j - T_{j-1} and its derivative.
  Eigen::RowVectorXd T(n), dT(n);
  T(0) = 1.0;
  dT(0) = 0.0;
  if (n > 1) {
    T(1) = tau;
    dT(1) = 1.0;
  }
  for (int j = 2; j < n; ++j) {
    T(j) = 2.0 * tau * T(j - 1) - T(j - 2);
    dT(j) = 2.0 * T(j - 1) + 2.0 * tau * dT(j - 1) - dT(j - 2);
  }
  const Eigen::RowVectorXd g = T * p.coefficients;
  // dg/dk = dg/dtau * dtau/dt * dt/dk,  dl/dk = (dg/dk - 2 g / k) / k^2.
  const Eigen::RowVectorXd dg = (dT * p.coefficients) * (2.0 / ((p.t1 - p.t0) * k));
  return make_table((dg - (2.0 / k) * g) / (k * k));
}

std::function<AeroTable(double)> interpolated_whitehead_aero(
    const CascadeGeometry& geometry, int blades, double elastic_axis, double k_min, double k_max,
    const AeroOptions& aero, const AeroInterpolantOptions& options) {
  auto interpolant = std::make_shared<const AeroInterpolant>(geometry, blades, elastic_axis, k_min,
                                                             k_max, aero, options);
  return [interpolant](double k) { return interpolant->table(k); };
}

}  // namespace bladerow
