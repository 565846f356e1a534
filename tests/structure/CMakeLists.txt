bladerow_add_test(test_structure
  test_blade_properties.cpp
  test_admissible_structure.cpp
  test_blade_row.cpp
  test_mistuning.cpp
  test_random_normal.cpp
  test_section_matrices.cpp)
