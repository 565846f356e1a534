# The LAPACK wrappers of lib/src/linalg/ against Eigen's solvers and their own invariants.
bladerow_add_test(test_linalg
  test_dense_eigen.cpp
  test_complex_schur.cpp
  test_dense_product.cpp)
