bladerow_add_test(test_fast
  test_block_circulant.cpp)
