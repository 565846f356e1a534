bladerow_add_test(test_solvers
  test_operators.cpp
  test_complex_frequency.cpp
  test_aero_table.cpp
  test_aero_table_csv.cpp
  test_formulations_agree.cpp
  test_equations_of_motion.cpp
  test_tuned.cpp
  test_alternating.cpp
  test_isolated_section.cpp
  test_forced_response.cpp
  test_response_peak.cpp
  test_whitehead_bound.cpp
  test_bad_input.cpp)

# The paper reproduction (NASA Rotor 12; flutter figures, then forced response and the example
# tables, shared helpers in rotor12_paper.hpp): needs the Whitehead aerodynamics and reads its inputs
# from examples/rotor12/.
bladerow_add_test(test_rotor12_paper test_rotor12_paper.cpp test_rotor12_response.cpp)
target_compile_definitions(test_rotor12_paper PRIVATE BLADEROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
