# Private link dependencies: FFTW3, SuiteSparse KLU and ARPACK-NG for the fast solvers
# (lib/src/fast/), OpenBLAS's LAPACK for the dense eigen-solves (lib/src/linalg/), as IMPORTED
# targets bladerow_dep::{fftw3,klu,arpack,lapack}, and Threads::Threads. Included by lib/CMakeLists.txt
# for the build and by the installed bladerowConfig.cmake, so that a consumer of the STATIC
# library can resolve the $<LINK_ONLY:...> entries of the exported link interface. None of
# these headers is reachable from lib/include/bladerow/ (they stay PRIVATE).
# Debian 12 ships no CMake package for SuiteSparse 5.12 and FFTW's CMake config is incomplete,
# so plain find_path / find_library are used (hints: CMAKE_PREFIX_PATH).
function(_bladerow_import_library target header suffix)
  # _bladerow_import_library(<target> <header> <include-suffix> <lib>...)
  if(TARGET ${target})
    return()
  endif()
  string(MAKE_C_IDENTIFIER "${target}" id)
  find_path(BLADEROW_${id}_INCLUDE_DIR ${header} PATH_SUFFIXES ${suffix})
  set(libs "")
  foreach(name ${ARGN})
    find_library(BLADEROW_${id}_${name}_LIBRARY ${name})
    if(NOT BLADEROW_${id}_${name}_LIBRARY)
      message(FATAL_ERROR "bladerow: library '${name}' not found (needed for ${target}); "
                          "on Debian: apt-get install libfftw3-dev libsuitesparse-dev libarpack2-dev "
                          "libopenblas-serial-dev")
    endif()
    list(APPEND libs ${BLADEROW_${id}_${name}_LIBRARY})
  endforeach()
  if(NOT BLADEROW_${id}_INCLUDE_DIR)
    message(FATAL_ERROR "bladerow: header '${header}' not found (needed for ${target})")
  endif()
  add_library(${target} INTERFACE IMPORTED)
  set_target_properties(${target} PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${BLADEROW_${id}_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${libs}")
endfunction()

_bladerow_import_library(bladerow_dep::fftw3 fftw3.h "" fftw3)
# std::thread (parallel sweeps, krylov_solver.hpp) and FFTW's planner mutex.
find_package(Threads REQUIRED)
_bladerow_import_library(bladerow_dep::klu klu.h suitesparse klu btf amd colamd suitesparseconfig)
_bladerow_import_library(bladerow_dep::arpack arpack.h arpack arpack)

# LAPACK (zgeev, zgees) from OpenBLAS, called through Fortran prototypes declared in
# lib/src/linalg/lapack.hpp (no header needed). The serial flavour is looked for first
# (Debian: libopenblas-serial-dev puts it in <libdir>/openblas-serial/): bladerow runs its own
# threads, so a threaded BLAS would oversubscribe the cores. Any libopenblas is accepted
# otherwise (then set OPENBLAS_NUM_THREADS=1). Hint: -DBLADEROW_OPENBLAS_LIBRARY=/path/libopenblas.so
if(NOT TARGET bladerow_dep::lapack)
  # PATH_SUFFIXES are tried before each search directory itself.
  find_library(BLADEROW_OPENBLAS_LIBRARY openblas PATH_SUFFIXES openblas-serial)
  if(NOT BLADEROW_OPENBLAS_LIBRARY)
    message(FATAL_ERROR "bladerow: library 'openblas' not found (LAPACK for the dense eigen-solves); "
                        "on Debian: apt-get install libopenblas-serial-dev")
  endif()
  add_library(bladerow_dep::lapack INTERFACE IMPORTED)
  set_target_properties(bladerow_dep::lapack PROPERTIES
    INTERFACE_LINK_LIBRARIES "${BLADEROW_OPENBLAS_LIBRARY}")
endif()

# Optional MPI (issue 14: studies split over ranks, lib/include/bladerow/statistics/study_mpi.hpp):
# BLADEROW_WITH_MPI defaults to ON when an MPI C++ toolchain is found (Debian: libopenmpi-dev
# openmpi-bin), OFF otherwise; the library builds and works without it (one rank). PRIVATE like
# the rest: mpi.h is not reachable from lib/include/bladerow/. The installed bladerowConfig.cmake
# sets BLADEROW_WITH_MPI to the build's value before including this file, so a consumer of the
# static library finds MPI too (bladerow_dep::mpi -> MPI::MPI_CXX).
if(NOT DEFINED BLADEROW_WITH_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  option(BLADEROW_WITH_MPI "MPI for run_study_mpi (statistics/study_mpi.hpp)" ${MPI_CXX_FOUND})
endif()
if(BLADEROW_WITH_MPI AND NOT TARGET bladerow_dep::mpi)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "bladerow: BLADEROW_WITH_MPI is ON but no MPI was found; "
                        "on Debian: apt-get install libopenmpi-dev openmpi-bin "
                        "(or configure with -DBLADEROW_WITH_MPI=OFF)")
  endif()
  add_library(bladerow_dep::mpi INTERFACE IMPORTED)
  set_target_properties(bladerow_dep::mpi PROPERTIES INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
