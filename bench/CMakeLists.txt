find_package(benchmark REQUIRED)
# One executable per topic; built, never run by the tests.
file(GLOB BLADEROW_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${BLADEROW_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bladerow::bladerow bladerow_test_support benchmark::benchmark
                                        bladerow_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
endforeach()
