# Tests of the `bladerow` executable itself: spawned as a user would run it, exit status,
# stdout and stderr checked. Only when the tool is built (BLADEROW_BUILD_APPS).
if(NOT TARGET bladerow_cli)
  return()
endif()
bladerow_add_test(test_cli test_cli.cpp)
target_compile_definitions(test_cli PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>")
add_dependencies(test_cli bladerow_cli)

# bladerow run / validate / plot: small cases against the library (test_cli_run); bad case files:
# exit 2, the located message, nothing written (test_cli_bad_case).
bladerow_add_test(test_cli_run test_cli_run.cpp)
target_compile_definitions(test_cli_run PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>"
                                                BLADEROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_run bladerow_cli)
bladerow_add_test(test_cli_bad_case test_cli_bad_case.cpp)
target_compile_definitions(test_cli_bad_case PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>"
                                                     BLADEROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_bad_case bladerow_cli)
# Input files as users hand them over: byte-order marks, duplicated CSV columns, directories.
bladerow_add_test(test_cli_input_files test_cli_input_files.cpp)
target_compile_definitions(test_cli_input_files PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>")
add_dependencies(test_cli_input_files bladerow_cli)

# Every shipped Rotor-12 example run by the tool, its tables against the library (~100 s of CPU;
# label `examples`: .ci/run skips it under the sanitizers).
bladerow_add_test(test_cli_examples test_cli_examples.cpp LABELS examples)
target_compile_definitions(test_cli_examples PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>"
                                                     BLADEROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_examples bladerow_cli)

# The fast paths through the tool (automatic and forced solver.method) against the dense
# E-matrix solve, modes.count, and a row above the former 4096-blade cap (a few seconds).
bladerow_add_test(test_cli_fast test_cli_fast.cpp)
target_compile_definitions(test_cli_fast PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>"
                                                 BLADEROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_fast bladerow_cli)

# Hardening (issue 13): output safety of run, UTF-8 JSON, stdout write errors, aero's domain,
# damaged input to plot (each input: exit status, one stderr line, nothing written).
bladerow_add_test(test_cli_harden test_cli_harden.cpp)
target_compile_definitions(test_cli_harden PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>")
add_dependencies(test_cli_harden bladerow_cli)
