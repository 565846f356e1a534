bladerow_add_test(test_fast
  test_block_circulant.cpp
  test_tuned_woodbury.cpp
  test_secular_eigen.cpp
  test_krylov.cpp
  test_least_stable.cpp
  test_schur_sweep.cpp
  test_solver_choice.cpp)
