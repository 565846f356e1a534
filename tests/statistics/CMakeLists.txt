bladerow_add_test(test_statistics
  test_counter_random.cpp
  test_random_model.cpp
  test_percentiles.cpp
  test_sample_quantities.cpp
  test_study.cpp)

# run_study_mpi: its own main() (the process's MpiSession), so GTest::gtest, not gtest_main.
add_executable(test_study_mpi test_study_mpi.cpp)
target_link_libraries(test_study_mpi PRIVATE bladerow::bladerow bladerow_test_support GTest::gtest
                                             bladerow_warnings)
target_include_directories(test_study_mpi PRIVATE ${PROJECT_SOURCE_DIR}/lib/src
                                                  ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(test_study_mpi DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
if(BLADEROW_WITH_MPI)
  # The same tests on 2 ranks. OpenMPI refuses to run as root (CI, containers) unless both
  # OMPI_ALLOW_RUN_AS_ROOT variables are set; --oversubscribe: 2 ranks even where fewer slots
  # are detected. Under the sanitizers, LeakSanitizer reports OpenMPI's own allocations that
  # live until exit (hwloc, PMIx, the transports): mpi.supp suppresses a leak only when its
  # allocation stack has a frame in those libraries (bladerow's own allocations stay checked);
  # fast_unwind_on_malloc=0 because OpenMPI's libraries have no frame pointers (the fast
  # unwinder stops before reaching them, and the suppressions would not match).
  add_test(NAME statistics_mpi_2ranks
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
                   $<TARGET_FILE:test_study_mpi>)
  set_tests_properties(statistics_mpi_2ranks PROPERTIES
    PROCESSORS 2 TIMEOUT 300 LABELS mpi
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/mpi.supp:fast_unwind_on_malloc=0")
endif()
