cmake_minimum_required(VERSION 3.25)
project(spacewalk VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A compiler cache, when one is installed, makes rebuilds across build folders cheap.
find_program(SPACEWALK_CCACHE ccache)
if(SPACEWALK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SPACEWALK_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${SPACEWALK_CCACHE})
endif()

option(SPACEWALK_BUILD_TESTS "Build the unit tests" ON)
option(SPACEWALK_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(SPACEWALK_BUILD_GUI "Build the OpenGL renderer and viewer" ON)
option(SPACEWALK_SANITIZE "Build with ASan + UBSan" OFF)
option(SPACEWALK_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(SPACEWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Source of the version string printed by `spacewalk --version`.
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/spacewalk/version.hpp @ONLY)

# Where tests find ../shared/data (relative to the source tree).
get_filename_component(SPACEWALK_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_subdirectory(src)
if(SPACEWALK_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SPACEWALK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPACEWALK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
