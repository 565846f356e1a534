# Tests of the `bladerow` executable itself: spawned as a user would run it, exit status,
# stdout and stderr checked. Only when the tool is built (BLADEROW_BUILD_APPS).
if(NOT TARGET bladerow_cli)
  return()
endif()
bladerow_add_test(test_cli test_cli.cpp)
target_compile_definitions(test_cli PRIVATE BLADEROW_CLI_PATH="$<TARGET_FILE:bladerow_cli>")
add_dependencies(test_cli bladerow_cli)
