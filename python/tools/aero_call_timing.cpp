// The C++ side of bench/python_overhead.py (issue 17's calling overhead): CPU time per call of
// cascade_coefficients_all for Rotor 12's geometry (s/c 0.534, stagger 55.6 deg), 56 blades,
// one k, averaged over `reps` calls. Prints "cpp_seconds_per_call <t>".
//   bladerow_aero_call_timing [k = 0.642] [reps = 200]
#include <bladerow/bladerow.hpp>
#include <cstdio>
#include <cstdlib>
#include <ctime>

int main(int argc, char** argv) {
  const double k = argc > 1 ? std::atof(argv[1]) : 0.642;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 200;
  const bladerow::CascadeGeometry g{0.534, 55.6 * 3.14159265358979323846 / 180.0};
  double sink = 0.0;
  sink += bladerow::cascade_coefficients_all(g, k, 56, 0.0)[1].l_hh().real();  // warm-up
  const std::clock_t start = std::clock();
  for (int i = 0; i < reps; ++i) {
    sink += bladerow::cascade_coefficients_all(g, k, 56, 0.0)[1].l_hh().real();
  }
  const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC / reps;
  std::printf("cpp_seconds_per_call %.9g\n(checksum %.6g)\n", seconds, sink);
  return 0;
}
