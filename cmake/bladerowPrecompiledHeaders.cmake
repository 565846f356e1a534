# Precompiled headers for bladerow's own targets (build and CI time; docs/layout.md, `cmake/`).
#
# Parsing Eigen/Dense costs ~1.5-2 s of CPU per translation unit with GCC 12, GoogleTest another
# ~1 s: most of the build's front-end time, paid ~200 times per configuration. Each family of
# targets therefore precompiles the third-party and standard headers it uses everywhere, once,
# with the explicit instantiation declarations of lib/src/linalg/eigen_instantiations.hpp
# (Eigen's decompositions on MatrixXcd compiled once instead of in every TU that uses them):
#   * the library (BLADEROW_PCH_LIBRARY_HEADERS), PIC, its own PCH;
#   * the tests: one PCH target (bladerow_test_pch, tests/CMakeLists.txt) that every test
#     executable reuses (REUSE_FROM), with GoogleTest;
#   * the command-line tool, and the benchmarks (one PCH reused by every bench_*).
# Apart from eigen_instantiations.hpp only headers from outside the project are precompiled, so
# a source still has to include what it uses (a build with -DBLADEROW_PCH=OFF checks that), and
# editing a project header does not rebuild a PCH. No source of the project defines a macro that
# these headers read (EIGEN_*, NDEBUG) before including them; one that must, sets
# SKIP_PRECOMPILE_HEADERS on its source file.
#
# ccache: a PCH is cacheable only with sloppiness pch_defines,time_macros (ccache manual,
# "Precompiled headers"); a ccache launcher (CMAKE_CXX_COMPILER_LAUNCHER=ccache) is therefore
# run through `env CCACHE_SLOPPINESS=...` for these targets, unless the launcher sets it.
option(BLADEROW_PCH "Precompile the third-party headers (Eigen, GoogleTest, the standard library)" ON)

set(BLADEROW_PCH_STD_HEADERS
    <algorithm> <cmath> <complex> <cstdio> <functional> <limits> <map> <memory> <optional>
    <sstream> <stdexcept> <string> <utility> <vector>)
# Eigen/Dense with the explicit instantiation declarations of the decompositions the library
# compiles once (lib/src/linalg/eigen_instantiations.hpp: the one project header here).
set(BLADEROW_PCH_LIBRARY_HEADERS <Eigen/Dense>
    ${PROJECT_SOURCE_DIR}/lib/src/linalg/eigen_instantiations.hpp ${BLADEROW_PCH_STD_HEADERS})
set(BLADEROW_PCH_TEST_HEADERS <gtest/gtest.h> ${BLADEROW_PCH_LIBRARY_HEADERS})

# bladerow_precompile(<target> HEADERS <header>... | REUSE_FROM <other-target>)
function(bladerow_precompile target)
  if(NOT BLADEROW_PCH)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "REUSE_FROM" "HEADERS")
  if(arg_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${arg_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${arg_HEADERS})
  endif()
  get_target_property(launcher ${target} CXX_COMPILER_LAUNCHER)
  if(launcher MATCHES "ccache" AND NOT launcher MATCHES "CCACHE_SLOPPINESS")
    set_property(TARGET ${target} PROPERTY CXX_COMPILER_LAUNCHER
                 env "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
                 ${launcher})
  endif()
endfunction()
