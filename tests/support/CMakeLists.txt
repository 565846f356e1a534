# Helpers shared by the test suites and the benchmarks (header-only): the shipped case reader
# (example_case.hpp), Rotor 12 from examples/rotor12/ (rotor12.hpp) and the small test models
# (models.hpp). Included as "support/<name>.hpp".
add_library(bladerow_test_support INTERFACE)
target_include_directories(bladerow_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bladerow_test_support
                           INTERFACE BLADEROW_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_link_libraries(bladerow_test_support INTERFACE bladerow::bladerow)
