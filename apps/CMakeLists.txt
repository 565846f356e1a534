# The `bladerow` command-line tool. Target bladerow_cli (the library owns the name `bladerow`),
# installed as bin/bladerow. One file per command (cmd_*.cpp), registered in commands.cpp.
add_executable(bladerow_cli
  main.cpp
  args.cpp
  commands.cpp
  cmd_aero.cpp)
set_target_properties(bladerow_cli PROPERTIES OUTPUT_NAME bladerow)
target_link_libraries(bladerow_cli PRIVATE bladerow::bladerow bladerow_warnings)
install(TARGETS bladerow_cli)  # RUNTIME goes to the default bin/
