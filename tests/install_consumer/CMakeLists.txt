# A program outside the project that uses an installed spacewalk through its CMake package
# (tests/install_consumer/run.cmake installs, configures, builds and runs it). It sets no C++
# standard: the imported targets carry the one their headers need.
cmake_minimum_required(VERSION 3.25)
project(spacewalk_consumer LANGUAGES CXX)

option(WITH_GUI "Also build against the GUI component" OFF)
if(WITH_GUI)
  find_package(spacewalk 0.1 CONFIG REQUIRED COMPONENTS GUI)
else()
  find_package(spacewalk 0.1 CONFIG REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE spacewalk::spacewalk)
# The package's version, for main.cpp to compare with the library's own.
target_compile_definitions(consumer PRIVATE PACKAGE_VERSION="${spacewalk_VERSION}")
if(WITH_GUI)
  add_executable(consumer_render render.cpp)
  target_link_libraries(consumer_render PRIVATE spacewalk::render)
endif()
