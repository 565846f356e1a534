bladerow_add_test(test_facade
  test_facade_flutter.cpp
  test_facade_modes.cpp
  test_facade_response.cpp
  test_facade_status.cpp)
