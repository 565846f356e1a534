# A project outside bladerow's build that uses only the installed package, as a user would:
#   cmake --install build --prefix /tmp/p
#   cmake -S tests/consumer -B /tmp/c -DCMAKE_PREFIX_PATH=/tmp/p && cmake --build /tmp/c
#   /tmp/c/bladerow_consumer
# Not part of the main build (tests/CMakeLists.txt does not add this folder); .ci/run drives it.
cmake_minimum_required(VERSION 3.25)
project(bladerow_consumer LANGUAGES CXX)

find_package(bladerow REQUIRED)

add_executable(bladerow_consumer main.cpp)
target_link_libraries(bladerow_consumer PRIVATE bladerow::bladerow)
