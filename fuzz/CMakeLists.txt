# libFuzzer targets of the bladerow input readers (docs/hardening.md). A separate project, built
# with clang (Debian: clang, libclang-rt-dev), so that CI compiles only the app sources the
# readers need; the library itself is linked from an existing Release build, not instrumented
# (its checks run, its coverage is not fed back):
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DBLADEROW_BUILD_DIR=build
#   cmake --build build-fuzz -j2
#   bash fuzz/run.sh build-fuzz 20          # every target 20 s over fuzz/corpus/<target>
cmake_minimum_required(VERSION 3.16)
project(bladerow_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

set(BLADEROW_BUILD_DIR "" CACHE PATH "a configured and built bladerow build folder (Release)")
set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_library(BLADEROW_LIBRARY bladerow PATHS ${BLADEROW_BUILD_DIR}/lib NO_DEFAULT_PATH REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
include(${root}/cmake/bladerowDependencies.cmake)

add_library(bladerow_prebuilt STATIC IMPORTED)
set_target_properties(bladerow_prebuilt PROPERTIES
  IMPORTED_LOCATION ${BLADEROW_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${root}/lib/include
  INTERFACE_LINK_LIBRARIES
    "Eigen3::Eigen;bladerow_dep::fftw3;bladerow_dep::klu;bladerow_dep::arpack;bladerow_dep::lapack;Threads::Threads")
if(TARGET bladerow_dep::mpi)  # a library built with MPI (BLADEROW_WITH_MPI, the default if found)
  set_property(TARGET bladerow_prebuilt APPEND PROPERTY INTERFACE_LINK_LIBRARIES bladerow_dep::mpi)
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -gline-tables-only -O1)

# The app sources the readers reach: the case reader and schema, the analyses' readers (each
# analysis file also holds its run, which the static library and the run helpers resolve).
set(apps ${root}/apps)
file(GLOB app_sources CONFIGURE_DEPENDS ${apps}/*.cpp)
list(FILTER app_sources EXCLUDE REGEX "/(main|commands|cmd_run|cmd_validate|cmd_plot)\\.cpp$")
add_library(bladerow_fuzz_apps STATIC ${app_sources})
target_include_directories(bladerow_fuzz_apps PUBLIC ${apps})
target_compile_definitions(bladerow_fuzz_apps PRIVATE BLADEROW_SOURCE_PLOT_SCRIPT="")
target_compile_options(bladerow_fuzz_apps PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                                  -fno-sanitize-recover=undefined -gline-tables-only -O1)
target_link_libraries(bladerow_fuzz_apps PUBLIC bladerow_prebuilt tomlplusplus::tomlplusplus)

foreach(target fuzz_case_reader fuzz_blade_csv fuzz_aero_args)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${fuzz_flags})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE bladerow_fuzz_apps)
endforeach()
