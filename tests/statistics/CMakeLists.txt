bladerow_add_test(test_statistics
  test_counter_random.cpp
  test_random_model.cpp
  test_percentiles.cpp
  test_sample_quantities.cpp
  test_study.cpp)
