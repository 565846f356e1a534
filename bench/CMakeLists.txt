find_package(benchmark REQUIRED)
# One executable per topic; built, never run by the tests.
file(GLOB BLADEROW_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
# One precompiled header (Google Benchmark, Eigen/Dense, the standard headers:
# cmake/bladerowPrecompiledHeaders.cmake) reused by every benchmark.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bench_pch.cpp
     CONTENT "// The owner of the benchmarks' precompiled header (bench/CMakeLists.txt).\n")
add_library(bladerow_bench_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/bench_pch.cpp)
target_link_libraries(bladerow_bench_pch PRIVATE bladerow::bladerow bladerow_test_support
                                                 benchmark::benchmark bladerow_warnings)
bladerow_precompile(bladerow_bench_pch HEADERS <benchmark/benchmark.h>
                                               ${BLADEROW_PCH_LIBRARY_HEADERS})
foreach(src ${BLADEROW_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bladerow::bladerow bladerow_test_support benchmark::benchmark
                                        bladerow_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
  bladerow_precompile(${name} REUSE_FROM bladerow_bench_pch)
endforeach()
