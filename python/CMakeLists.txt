# The Python module `bladerow` (pybind11; issue 17). Configured from the top-level
# CMakeLists.txt when Debian's /usr/bin/python3 (or Python_EXECUTABLE), its development files
# and pybind11 are found (BLADEROW_BUILD_PYTHON). The binding is split into a few translation
# units (one per part of the surface) so that `-j2` compiles them in parallel.
#
#   build/python/bladerow.cpython-*.so + bladerow.pyi   importable from the build tree
#   cmake --install build --component python            into BLADEROW_PYTHON_INSTALL_DIR
#
# NO_EXTRAS: no link-time optimisation and no stripping (LTO would move the compile time into
# one serial link step; the module calls the static library, which is not LTO-compiled).
pybind11_add_module(bladerow_python MODULE NO_EXTRAS
  src/module.cpp src/bind_model.cpp src/bind_aero.cpp src/bind_results.cpp src/bind_analysis.cpp
  src/bind_statistics.cpp)
set_target_properties(bladerow_python PROPERTIES OUTPUT_NAME bladerow
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(bladerow_python PRIVATE bladerow::bladerow bladerow_warnings)
configure_file(bladerow.pyi ${CMAKE_CURRENT_BINARY_DIR}/bladerow.pyi COPYONLY)

# Relative to the prefix: /usr/local/lib/python3.11/dist-packages for the default prefix, a
# directory on Debian's /usr/bin/python3 sys.path; any other prefix: add it to PYTHONPATH.
set(BLADEROW_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python module (relative: under the prefix)")
install(TARGETS bladerow_python LIBRARY DESTINATION ${BLADEROW_PYTHON_INSTALL_DIR}
        COMPONENT python)
install(FILES bladerow.pyi DESTINATION ${BLADEROW_PYTHON_INSTALL_DIR} COMPONENT python)

# The pytest suite (python/tests), label `python`: the module from the build tree, the
# command-line tool for the C++ side of the same rows.
if(BLADEROW_BUILD_TESTS)
  set(_bladerow_cli "")  # the tests that need the tool skip without it
  if(TARGET bladerow_cli)
    set(_bladerow_cli $<TARGET_FILE:bladerow_cli>)
  endif()
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};BLADEROW_CLI=${_bladerow_cli};BLADEROW_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# The calling-overhead benchmark's C++ side (bench/python_overhead.py runs it).
if(BLADEROW_BUILD_BENCH)
  add_executable(bladerow_aero_call_timing tools/aero_call_timing.cpp)
  target_link_libraries(bladerow_aero_call_timing PRIVATE bladerow::bladerow bladerow_warnings)
endif()
