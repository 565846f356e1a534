bladerow_add_test(test_aero
  test_exp_integral.cpp
  test_row_kernel.cpp
  test_isolated_limit.cpp
  test_cascade_properties.cpp
  test_convergence.cpp
  test_bad_input.cpp
  test_fast_path.cpp)
