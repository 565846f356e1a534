# Tests of the `bladerow` executable itself: spawned as a user would run it, exit status,
# stdout and stderr checked. Only when the tool is built (BLADEROW_BUILD_APPS).
if(NOT TARGET bladerow_cli)
  return()
endif()

# bladerow_cli_test(<name> [SOURCE_DIR] [LABELS <label...>]): <name>.cpp as a test of the built
# tool (BLADEROW_CLI_PATH), built after it; SOURCE_DIR also defines BLADEROW_SOURCE_DIR (the
# repository root, for the shipped examples).
function(bladerow_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SOURCE_DIR" "" "LABELS")
  bladerow_add_test(${name} ${name}.cpp LABELS ${arg_LABELS})
  target_compile_definitions(${name} PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>")
  if(arg_SOURCE_DIR)
    target_compile_definitions(${name} PRIVATE BLADEROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  add_dependencies(${name} bladerow_cli)
endfunction()

bladerow_cli_test(test_cli)

# bladerow run / validate / plot: small cases against the library (test_cli_run); bad case files:
# exit 2, the located message, nothing written (test_cli_bad_case).
bladerow_cli_test(test_cli_run SOURCE_DIR)
bladerow_cli_test(test_cli_bad_case SOURCE_DIR)
# Input files as users hand them over: byte-order marks, duplicated CSV columns, directories.
bladerow_cli_test(test_cli_input_files)

# Every shipped Rotor-12 example run by the tool, its tables against the library (~100 s of CPU;
# label `examples`: .ci/run skips it under the sanitizers).
bladerow_cli_test(test_cli_examples SOURCE_DIR LABELS examples)

# The fast paths through the tool (automatic and forced solver.method) against the dense
# E-matrix solve, modes.count, and a row above the former 4096-blade cap (a few seconds).
bladerow_cli_test(test_cli_fast SOURCE_DIR)

# Hardening (issue 13): output safety of run, UTF-8 JSON, stdout write errors, aero's domain,
# damaged input to plot (each input: exit status, one stderr line, nothing written).
bladerow_cli_test(test_cli_harden)

# [statistics] (issue 14): samples.csv against the library's run_sample and the tool's own
# single-row analyses, sigma = 0, validate == run on bad [statistics] values; --resume of an
# interrupted study equals an uninterrupted run (a few seconds).
bladerow_cli_test(test_cli_statistics)
bladerow_cli_test(test_cli_statistics_resume)

# Issue 13's property: random hostile field values of small rows through validate and run
# (run never rejects what validate accepted; no crash, no non-finite number with exit 0), and
# through aero (~20 s Release; fewer draws under the sanitizers).
bladerow_cli_test(test_cli_property)
# The structural admissible domain through the tool; devices and FIFOs as input files.
bladerow_cli_test(test_cli_harden_domain)
# mpirun -n 2 of a study equals one process (skipped without MPI).
bladerow_cli_test(test_cli_statistics_mpi)
# [arrangement] and [design] (issue 15): the tables' columns, the permutation, fixed slots and a
# binding unbalance limit, the optimised value and the design threshold against dense E-matrix
# solves built in the test, bad values with FILE:LINE: FIELD and exit 2 (a few seconds).
bladerow_cli_test(test_cli_arrangement)
bladerow_cli_test(test_cli_arrangement_design SOURCE_DIR)
# Compressible flow (issue 16): [aero] mach / theory, bad values, a subsonic flutter point on
# subsonic tables, M = 0 = the incompressible case, the matched point V_F = M a_inf, results.json's
# acoustic resonances against their closed form (N = 3, a few seconds).
bladerow_cli_test(test_cli_compressible SOURCE_DIR)
