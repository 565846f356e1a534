cmake_minimum_required(VERSION 3.25)
project(bladerow VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Flutter and forced response of mistuned blade rows (Kaza & Kielb 1981)")

# Tests, benchmarks and apps default ON only when bladerow is the top-level project.
option(BLADEROW_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(BLADEROW_BUILD_BENCH "Build the Google Benchmark executables" ${PROJECT_IS_TOP_LEVEL})
option(BLADEROW_BUILD_APPS "Build the bladerow command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(BLADEROW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(bladerowPrecompiledHeaders)  # BLADEROW_PCH, bladerow_precompile()

# Warnings are a per-target property (never global flags); see bladerow_warnings().
add_library(bladerow_warnings INTERFACE)
target_compile_options(bladerow_warnings INTERFACE -Wall -Wextra -Wpedantic)

# UBSan without its `null` and `alignment` checks: ASan already traps a null dereference
# (SEGV report), and those two checks on every reference binding of Eigen's templates tripled
# the compile time of the sanitizer build (lib/src/fast/least_stable_eigen.cpp: 75 s -> 26 s;
# ASan alone 23 s), which CI's 30 minutes could no longer hold. Every other UBSan check stays.
# ASan's use-after-scope instrumentation (a poisoned stack slot per temporary's lifetime) is off
# for the same reason: on Eigen's expression temporaries it cost up to ~35 % of a translation
# unit's compile (lib/src/fast/circulant_preconditioner.cpp at -O1: 18.7-22.4 s -> 13.8 s of
# CPU, session 10); the whole sanitizer build went from ~596 s to ~559 s in CI. Heap, global and
# stack-buffer overflows, use-after-free, double free and leaks are still detected; only a
# stack object used after its block has ended is not.
if(BLADEROW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment
                      -fno-sanitize-address-use-after-scope
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(lib)
if(BLADEROW_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(BLADEROW_BUILD_TESTS OR BLADEROW_BUILD_BENCH)
  add_subdirectory(tests/support)  # shared by the tests and the benchmarks
endif()
if(BLADEROW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BLADEROW_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- Python bindings (python/, issue 17) ---------------------------------------
# Debian's interpreter when it exists (a pyenv python3 first on PATH lacks numpy). Off by
# default in the sanitizer build: an ASan-instrumented extension needs libasan preloaded into
# python. pybind11 is looked for only when the interpreter's development files are there.
set(_bladerow_python_found OFF)
if(PROJECT_IS_TOP_LEVEL)
  if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.7 QUIET COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
    if(pybind11_FOUND AND NOT BLADEROW_SANITIZE)
      set(_bladerow_python_found ON)
    endif()
  endif()
endif()
option(BLADEROW_BUILD_PYTHON "Build the Python module (python/)" ${_bladerow_python_found})
if(BLADEROW_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "BLADEROW_BUILD_PYTHON: pybind11 / Python development files not found "
                        "(Debian: python3-dev pybind11-dev)")
  endif()
  add_subdirectory(python)
endif()

# ---- install / export -------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS bladerow EXPORT bladerowTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Only the public headers (cmake/bladerowPublicHeaders.cmake), never the building blocks.
include(bladerowPublicHeaders)
foreach(_header IN LISTS BLADEROW_PUBLIC_HEADERS)
  get_filename_component(_dir ${_header} DIRECTORY)
  install(FILES lib/include/${_header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${_dir})
endforeach()
install(EXPORT bladerowTargets NAMESPACE bladerow::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bladerow)
configure_package_config_file(cmake/bladerowConfig.cmake.in
  ${PROJECT_BINARY_DIR}/bladerowConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bladerow)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bladerowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bladerowConfig.cmake
              ${PROJECT_BINARY_DIR}/bladerowConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/bladerowDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bladerow)
