// The installed package through its one header (README.md, "Using the library"): a Rotor-12-like
// row (s/c 0.534, stagger 55.6 deg, mu 258.5, omega_h/omega0 0.357, zeta 0.002) with random
// omega_alpha mistuning (sigma 1 %): the flutter speed of 56 blades, the 4 least stable modes
// of 4096 blades at k = 1.2, a wake response. Exit status 1 if a result is not usable.
#include <bladerow/bladerow.hpp>

#include <cstdio>

using namespace bladerow;

Problem rotor(int blades) {
  BladeProperties blade;
  blade.mu = 258.5;
  blade.r_alpha = 0.5774;
  blade.omega_h = 0.357;
  blade.zeta_h = blade.zeta_alpha = 0.002;
  const BladeRow tuned = make_tuned_row(blades, blade, DofModel::Coupled);
  return {
      apply_deviations(tuned, BladeField::OmegaAlpha, random_normal_deviations(blades, 0.01, 7)),
      AeroSource::whitehead({0.534, 55.6 * 3.14159265358979 / 180.0})};
}

bool usable(const char* what, const Summary& result) {
  std::printf("%s: %s\n", what, result.BriefReport().c_str());
  return result.IsSolutionUsable();
}

int main() {
  Problem row56 = rotor(56), row4096 = rotor(4096);
  row56.k_range = {0.3, 1.6, 20};
  AnalysisOptions four;
  four.count = 4;
  const FlutterResult flutter = solve_flutter(row56);
  const int failed = !usable("flutter, N = 56", flutter) +
                     !usable("least stable, N = 4096", solve_least_stable(row4096, 1.2, four)) +
                     !usable("response, N = 56", solve_forced_response(row56, 1.2, {11, 1.0}, 1.0));
  if (flutter.flutter_speed()) std::printf("V_F/(b omega0) = %.10f\n", *flutter.flutter_speed());
  return failed == 0 ? 0 : 1;
}
