# The `bladerow` command-line tool. Target bladerow_cli (the library owns the name `bladerow`),
# installed as bin/bladerow. main.cpp dispatches; each command is one file cmd_<name>.cpp,
# registered in commands.cpp. Every .cpp here is part of the tool (glob, as lib/ does), so a new
# command or helper is a new file, with no edit here.
file(GLOB BLADEROW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bladerow_cli ${BLADEROW_CLI_SOURCES})
set_target_properties(bladerow_cli PROPERTIES OUTPUT_NAME bladerow)
target_link_libraries(bladerow_cli PRIVATE bladerow::bladerow bladerow_warnings)
install(TARGETS bladerow_cli)  # RUNTIME goes to the default bin/
