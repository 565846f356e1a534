find_package(GTest REQUIRED)
include(GoogleTest)

# bladerow_add_test(<name> <sources...> [LABELS <label...>]): one GoogleTest executable,
# registered with CTest (every test of it carries the labels). Tests may include the library's
# private headers (lib/src) to test detail code, and the shared helpers of tests/support/
# ("support/<name>.hpp").
function(bladerow_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LABELS")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE bladerow::bladerow bladerow_test_support GTest::gtest_main
                                        bladerow_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src ${CMAKE_CURRENT_SOURCE_DIR})
  if(arg_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS "${arg_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
  endif()
endfunction()

# Each folder owns its CMakeLists.txt.
foreach(dir aero aero_vlm structure solvers linalg fast flutter facade cli statistics)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
