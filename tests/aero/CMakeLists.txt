bladerow_add_test(test_aero
  test_exp_integral.cpp
  test_row_kernel.cpp
  test_isolated_limit.cpp
  test_cascade_properties.cpp
  test_convergence.cpp
  test_bad_input.cpp
  test_fast_path.cpp
  test_aero_interpolant.cpp
  test_admissible_domain.cpp)

# Issue 16: the subsonic cascade (its own executable: the lattice reference is the slow part).
bladerow_add_test(test_aero_subsonic
  test_subsonic_cascade.cpp
  test_subsonic_resonance.cpp
  test_subsonic_lattice.cpp
  test_subsonic_possio.cpp
  test_lerch_tail.cpp
  subsonic_lattice.cpp)
