#include "subsonic_lattice.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace bladerow::test {

namespace {

using cdouble = std::complex<double>;

struct Mode {
  cdouble vu, vd, lu, ld;
};

Mode mode(const LatticeCase& c, long m) {
  const double cs = std::cos(c.stagger), sn = std::sin(c.stagger), k = c.k;
  const double sig = (c.beta + 2.0 * M_PI * m) / c.s;
  const AxialRoots roots = axial_roots(c.stagger, k, c.mach, sig);
  const cdouble gd = roots.down, gu = roots.up;
  const double A = roots.A;
  auto amp = [&](cdouble g) {
    const cdouble v = sig * cs - g * sn;
    return cdouble(0.0, 1.0 / c.s) * v * v / (A * (gd - gu));
  };
  Mode o;
  o.lu = sig * sn + gu * cs;
  o.ld = sig * sn + gd * cs;
  o.vu = amp(gu) / (cdouble(0.0, 1.0) * (k + o.lu));
  o.vd = amp(gd) / (cdouble(0.0, 1.0) * (k + o.ld));
  return o;
}

// W = sum_m (v_u - v_d - W_inf), Richardson-extrapolated in the symmetric truncation N
// (partial sums S_N = W + a/N + b/N^2 + ...).
cdouble wake_sum(const LatticeCase& c) {
  const long big = 100000000L;
  const Mode p = mode(c, big), q = mode(c, -big);
  const cdouble w_inf = 0.5 * ((p.vu - p.vd) + (q.vu - q.vd));
  const long n0 = 1000L * static_cast<long>(std::ceil(std::max(1.0, c.s / 2.0)));
  std::vector<cdouble> T;
  cdouble S = 0.0;
  long done = -1;  // modes summed: |m| <= done
  for (int level = 0; level < 4; ++level) {
    const long N = n0 << level;
    for (long m = done + 1; m <= N; ++m) {
      const Mode a = mode(c, m);
      S += a.vu - a.vd - w_inf;
      if (m > 0) {
        const Mode b = mode(c, -m);
        S += b.vu - b.vd - w_inf;
      }
    }
    done = N;
    T.push_back(S);
  }
  for (int j = 1; j < 4; ++j) {
    const double f = std::pow(2.0, j);
    for (int i = 3; i >= j; --i) T[i] = (f * T[i] - T[i - 1]) / (f - 1.0);
  }
  return T[3];
}

// K(x), x != 0: the modes until every further one is below e^{-45}.
cdouble kernel(const LatticeCase& c, double x, cdouble W) {
  cdouble S = 0.0;
  const double sig_keep = 10.0 + 4.0 * c.k / (1.0 - c.mach);
  for (long m = 0;; ++m) {
    bool any = false;
    for (long mm : {m, -m - 1}) {
      const Mode o = mode(c, mm);
      const cdouble lam = x < 0.0 ? o.lu : o.ld, v = x < 0.0 ? o.vu : o.vd;
      const cdouble e = cdouble(0.0, 1.0) * lam * x;
      const double sig = std::abs((c.beta + 2.0 * M_PI * mm) / c.s);
      if (e.real() > -45.0 || sig < sig_keep) {
        any = true;
        S += v * std::exp(e);
      }
    }
    if (!any) break;
  }
  if (x > 0.0) S += std::exp(cdouble(0.0, -c.k * x)) * W;
  return S;
}

detail::CanonicalForces lattice_level(const LatticeCase& c, int n, cdouble W) {
  const double h = 2.0 / n;
  std::vector<cdouble> kd(2 * n);  // K((d + 1/2) h), d = -n .. n-1
  for (int d = -n; d < n; ++d) kd[d + n] = kernel(c, (d + 0.5) * h, W);
  Eigen::MatrixXcd A(n, n), rhs(n, 3);
  const cdouble ik(0.0, c.k);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = kd[i - j + n];
    const double x = -1.0 + (i + 0.75) * h;
    rhs(i, 0) = -ik;                 // heave h/b = 1 (down)
    rhs(i, 1) = -(1.0 + ik * x);     // pitch about mid-chord
    rhs(i, 2) = -std::exp(-ik * x);  // cancels the unit gust e^{-ikx}
  }
  const Eigen::MatrixXcd L = A.partialPivLu().solve(rhs);
  detail::CanonicalForces f;
  for (int col = 0; col < 3; ++col) {
    for (int j = 0; j < n; ++j) {
      f.F(col) += L(j, col);
      f.X(col) += L(j, col) * (-1.0 + (j + 0.25) * h);
    }
  }
  return f;
}

}  // namespace

AxialRoots axial_roots(double stagger, double k, double mach, double sigma) {
  const double cs = std::cos(stagger), M2 = mach * mach;
  AxialRoots out;
  out.A = 1.0 - M2 * cs * cs;
  const double om = k + sigma * std::sin(stagger);
  const double D = M2 * om * om - out.A * sigma * sigma;
  if (D < 0.0) {
    const double r = std::sqrt(-D);
    out.down = cdouble(M2 * om * cs, r) / out.A;
    out.up = cdouble(M2 * om * cs, -r) / out.A;
  } else {
    const double r = std::sqrt(D), sg = om > 0.0 ? 1.0 : -1.0;
    out.down = (M2 * om * cs - sg * r) / out.A;
    out.up = (M2 * om * cs + sg * r) / out.A;
  }
  return out;
}

detail::CanonicalForces lattice_forces(const LatticeCase& c, int n0, int levels, double* err) {
  const cdouble W = wake_sum(c);
  std::vector<Eigen::Matrix<cdouble, 6, 1>> T;
  for (int l = 0; l < levels; ++l) {
    const detail::CanonicalForces f = lattice_level(c, n0 << l, W);
    Eigen::Matrix<cdouble, 6, 1> v;
    v << f.F, f.X;
    T.push_back(v);
  }
  Eigen::Matrix<cdouble, 6, 1> last_correction = Eigen::Matrix<cdouble, 6, 1>::Zero();
  for (int j = 1; j < levels; ++j) {
    const double f = std::pow(2.0, j);
    for (int i = levels - 1; i >= j; --i) {
      const Eigen::Matrix<cdouble, 6, 1> next = (f * T[i] - T[i - 1]) / (f - 1.0);
      if (i == levels - 1) last_correction = next - T[i];
      T[i] = next;
    }
  }
  if (err) {
    *err = last_correction.cwiseAbs().maxCoeff() / T[levels - 1].cwiseAbs().maxCoeff();
  }
  detail::CanonicalForces out;
  out.F = T[levels - 1].head<3>();
  out.X = T[levels - 1].tail<3>();
  return out;
}

}  // namespace bladerow::test
