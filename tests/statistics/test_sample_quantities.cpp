// The per-sample quantities at fixed k against the dense E-matrix references on small rows
// (Kaza & Kielb eq. (10)-(15) literally, Eigen's eigen-solver, one LU per frequency):
// band peaks (band_peak.hpp) for the three DOF models and both backends, the least stable
// mode and its 1/IPR (least_stable_mode.hpp), and Whitehead's bound (1 + sqrt(N))/2 for
// 1-DOF rows with equal damping, sampled by a study.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "bladerow/solvers/eigen_solve.hpp"
#include "bladerow/statistics/least_stable_mode.hpp"
#include "study_rows.hpp"

namespace bladerow {
namespace {

using namespace stats_test;

struct BandCase {
  DofModel dof;
  double lo, hi;  // a band around the DOF's resonances
};

/// The dense E-matrix peak over [lo, hi]: a fine uniform grid and golden sections
/// (solvers/response_peak.hpp), independent of band_peak's grid and modal form.
ResponsePeak dense_peak(const BladeRow& row, const AeroTable& table, int R, double lo, double hi) {
  const AeroelasticSystem sys = assemble_system(row, table, Formulation::EMatrix);
  PeakSearchOptions o;
  o.dof = amplitude_dof(row.dof);
  o.grid_points = 2001;
  o.refined_candidates = 8;
  o.tolerance = 1e-13;
  return find_response_peak(
      [&](double w) {
        return solve_response(sys, {R, 1.0}, w).blades;
      },
      lo, hi, o);
}

TEST(SampleQuantities, BandPeakEqualsTheDenseEMatrixPeak) {
  const int n = 5;
  const AeroTable table = direct_table(n, 1.2);
  for (const BandCase& c :
       {BandCase{DofModel::Coupled, 0.95, 1.05}, BandCase{DofModel::TorsionOnly, 0.95, 1.05},
        BandCase{DofModel::BendingOnly, 0.33, 0.38}}) {
    RandomModel m = omega_alpha_model();
    if (c.dof == DofModel::BendingOnly) m.properties[0].field = BladeField::OmegaH;
    const BladeRow tuned = make_tuned_row(n, rotor12_blade(0.005), c.dof);
    const BladeRow row = sample_row(tuned, m, 0.02, sample_seed(8, 1));
    FrequencyBand band{c.lo, c.hi, 101};
    std::vector<ResponsePeak> refs;  // the reference once per engine order, for both backends
    for (int R = 0; R < n; ++R) refs.push_back(dense_peak(row, table, R, c.lo, c.hi));
    for (const SpectrumBackend backend : {SpectrumBackend::Lapack, SpectrumBackend::Eigen}) {
      const RowSpectrum sp = row_spectrum(row, table, 1.2, backend, true);
      for (int R = 0; R < n; ++R) {
        const BandPeak p = band_peak(sp, {R, 1.0}, band);
        const ResponsePeak& ref = refs[static_cast<std::size_t>(R)];
        EXPECT_NEAR(p.amplitude / ref.amplitude, 1.0, 1e-10)
            << ToString(c.dof) << " R = " << R << " " << ToString(backend);
        EXPECT_EQ(p.blade, ref.blade);
        EXPECT_NEAR(p.omega_ratio, ref.omega_ratio, 1e-5);
        // The value at the peak found equals the E-matrix LU there.
        const ForcedResponse at = response_e_matrix(row, table, {R, 1.0}, p.omega_ratio);
        const int col = c.dof == DofModel::BendingOnly ? 0 : 1;
        EXPECT_NEAR(at.blades.col(col).cwiseAbs().maxCoeff() / p.amplitude, 1.0, 1e-12);
        EXPECT_LT(p.residual, 1e-13);  // ~ N d eps
        EXPECT_TRUE(std::isnan(p.modal_difference));
        // The dense check: the LU's amplitude at the same peak.
        BandPeakOptions checked;
        checked.dense_check = true;
        const BandPeak d = band_peak(sp, {R, 1.0}, band, checked);
        EXPECT_EQ(d.omega_ratio, p.omega_ratio);
        EXPECT_LT(d.modal_difference, 1e-12);
        EXPECT_NEAR(d.amplitude / p.amplitude, 1.0, 1e-12);
      }
    }
  }
}

TEST(SampleQuantities, LeastStableModeEqualsTheDenseEMatrixMode) {
  for (const DofModel dof : {DofModel::Coupled, DofModel::TorsionOnly}) {
    for (const double k : {0.5, 1.2}) {
      const int n = 7;
      const AeroTable table = direct_table(n, k);
      const BladeRow row = sample_row(make_tuned_row(n, rotor12_blade(0.001), dof),
                                      omega_alpha_model(), 0.02, sample_seed(21, 4));
      const EigenResult ref = eigen_e_matrix(row, table);
      const double ref_ipr = 1.0 / inverse_participation_ratio(ref.least_stable().blades);
      for (const bool vectors : {true, false}) {
        const LeastStableMode m =
            least_stable_mode(row_spectrum(row, table, k, SpectrumBackend::Lapack, vectors));
        EXPECT_NEAR(m.frequency.mu_bar, ref.least_stable().frequency.mu_bar, 1e-12);
        EXPECT_NEAR(m.frequency.nu_bar, ref.least_stable().frequency.nu_bar, 1e-12);
        EXPECT_NEAR(m.inverse_ipr / ref_ipr, 1.0, 1e-10) << "vectors " << vectors;
        EXPECT_LT(m.residual, 1e-13);
        EXPECT_EQ(m.k, k);
      }
    }
  }
}

bool same_matrix(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(std::complex<double>) * a.size()) == 0;
}

// The aerodynamic part assembled once (PhysicalAero, as a study does) gives the same bits as
// the full assembly of every sample (which the two tests above check against the E-matrix).
TEST(SampleQuantities, CachedAerodynamicsGiveTheFullAssemblysBits) {
  const int n = 6;
  const double k = 0.9;
  const AeroTable table = direct_table(n, k);
  for (const DofModel dof : {DofModel::Coupled, DofModel::TorsionOnly, DofModel::BendingOnly}) {
    const BladeRow tuned = make_tuned_row(n, rotor12_blade(0.003), dof);
    const PhysicalAero aero = physical_aero(tuned, table, k);
    RandomModel m = omega_alpha_model();
    PropertyModel mass;
    mass.field = BladeField::Mu;
    m.properties.push_back(mass);
    const BladeRow row = sample_row(tuned, m, 0.03, sample_seed(3, 2));
    EXPECT_TRUE(aero.fits(row));
    const RowSpectrum full = row_spectrum(row, table, k, SpectrumBackend::Lapack, true);
    const RowSpectrum cached = row_spectrum(row, table, aero, SpectrumBackend::Lapack, true);
    EXPECT_TRUE(same_matrix(full.system.op.dense(), cached.system.op.dense())) << ToString(dof);
    EXPECT_TRUE(same_matrix(full.system.wake_rhs, cached.system.wake_rhs));
    EXPECT_TRUE(same_matrix(full.system.to_blades, cached.system.to_blades));
    EXPECT_TRUE(same_matrix(full.system.to_waves, cached.system.to_waves));
    EXPECT_TRUE(same_matrix(full.gamma, cached.gamma));
    EXPECT_TRUE(same_matrix(full.modal_wake, cached.modal_wake));
    EXPECT_EQ(cached.k, k);
  }
  // A row it does not fit (a mistuned elastic axis) is assembled in full.
  const BladeRow tuned = make_tuned_row(n, rotor12_blade(0.003), DofModel::Coupled);
  BladeRow axes = tuned;
  axes.blades[2].a = 0.05;
  const PhysicalAero aero = physical_aero(tuned, table, k);
  EXPECT_FALSE(aero.fits(axes));
  EXPECT_TRUE(same_matrix(row_spectrum(axes, table, k, SpectrumBackend::Eigen, false).gamma,
                          row_spectrum(axes, table, aero, SpectrumBackend::Eigen, false).gamma));
  EXPECT_THROW(physical_aero(axes, table, k), std::invalid_argument);
}

// Whitehead (1966): one DOF per blade, frequency mistuning, equal modal damping in every wave
// (a synthetic table: Re l_aa,r varies with r, Im l_aa,r does not) => the largest blade's peak
// never exceeds (1 + sqrt(N))/2 times the tuned peak (tests/solvers/test_whitehead_bound.cpp
// has the proof in this setting).
TEST(SampleQuantities, TorsionRowWithEqualDampingStaysBelowWhiteheadsBound) {
  const int n = 8;
  AeroTable table;
  table.elastic_axis = 0.0;
  for (int r = 0; r < n; ++r) {
    AeroCoefficients a;
    a.motion(1, 1) = std::complex<double>(0.15 * std::cos(2.0 + 1.7 * r), -0.04);
    a.motion(0, 0) = 1.0;
    a.wake = Eigen::Vector2cd(0.0, std::complex<double>(0.8, 0.6));
    table.per_r.push_back(a);
  }
  BladeProperties b;
  b.mu = 4.0;  // mu r_alpha^2 = 1
  b.r_alpha = 0.5;
  b.omega_h = 0.5;
  b.omega_alpha = 1.0;
  StudySpec s;
  s.tuned = make_tuned_row(n, b, DofModel::TorsionOnly);
  s.aero = AeroSource::tables([table](double) { return table; }, "synthetic");
  s.model = omega_alpha_model();
  s.levels = {0.02, 0.05, 0.1};
  s.samples = 40;
  s.seed = 5;
  s.response = StudyResponse{};
  s.response->k = 1.0;
  s.response->engine_orders = {1, 4};
  s.response->band = FrequencyBand{0.6, 1.6, 201};
  StudyOptions o;
  o.threads = 1;
  const StudyResult r = run_study(s, o);
  ASSERT_EQ(r.status, Status::Converged) << r.message;
  const double bound = 0.5 * (1.0 + std::sqrt(static_cast<double>(n)));
  double worst = 0.0;
  for (const SampleRecord& rec : r.records) {
    ASSERT_EQ(rec.status, Status::Converged) << rec.message;
    EXPECT_LE(rec.value, bound * (1.0 + 1e-10));
    worst = std::max(worst, rec.value);
  }
  EXPECT_GT(worst, 1.2);  // the mistuning does amplify: the check is not empty
  std::printf("[ whitehead ] N = %d: worst sampled amplification %.4f, bound %.4f\n", n, worst,
              bound);
}

}  // namespace
}  // namespace bladerow
