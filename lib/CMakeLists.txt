# Every .cpp under src/ is part of the library: one concept per file, folders by physics
# (aero/, structure/, operators/, solvers/, io/). CONFIGURE_DEPENDS re-globs on build.
file(GLOB_RECURSE BLADEROW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bladerow ${BLADEROW_SOURCES})
add_library(bladerow::bladerow ALIAS bladerow)
target_compile_features(bladerow PUBLIC cxx_std_17)
target_include_directories(bladerow
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bladerow PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:bladerow_warnings>)
set_target_properties(bladerow PROPERTIES POSITION_INDEPENDENT_CODE ON)
