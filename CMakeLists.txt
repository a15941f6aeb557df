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
option(SPACEWALK_BUILD_PYTHON "Build the Python module (when pybind11 and NumPy are found)" ON)
option(SPACEWALK_BUILD_EXAMPLES "Build the numbered examples (examples/)" ON)

include(GNUInstallDirs)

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
# No fused multiply–add: the page (web/) rounds every product, so the command line must too
# for both to compute the same bits (core/math.hpp).
add_compile_options(-ffp-contract=off)

# Source of the version string printed by `spacewalk --version`.
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/spacewalk/version.hpp @ONLY)

# Where the CMake package files are installed (cmake/spacewalkConfig.cmake.in).
set(SPACEWALK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/spacewalk)

# The test suite reads only the repository (tests/data, tests/hostile). Pointing this at a
# collection of real meshes with per-folder READMEs (the layout tests/test_io_shared.cpp
# expects) adds the tests about that collection and uses its files as fuzzing seeds.
set(SPACEWALK_SHARED_DATA "" CACHE PATH
  "Optional folder of third-party meshes for the extra tests in tests/test_io_shared.cpp")
if(SPACEWALK_SHARED_DATA AND NOT IS_DIRECTORY "${SPACEWALK_SHARED_DATA}")
  message(FATAL_ERROR "SPACEWALK_SHARED_DATA=${SPACEWALK_SHARED_DATA} is not a folder")
endif()

add_subdirectory(src)
if(SPACEWALK_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SPACEWALK_BUILD_TESTS)
  enable_testing()
endif()
# The Python module and the examples register their own tests; tests/ comes after them (its
# install test imports the installed module). An ASan build cannot be loaded into an
# uninstrumented Python interpreter.
if(SPACEWALK_BUILD_PYTHON AND NOT SPACEWALK_SANITIZE)
  add_subdirectory(python)
endif()
if(SPACEWALK_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SPACEWALK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SPACEWALK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# ---- The installed CMake package: find_package(spacewalk CONFIG [COMPONENTS GUI]). --------
# The version comes from project(VERSION) above, like `spacewalk --version`.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/spacewalkConfig.cmake.in
  ${CMAKE_BINARY_DIR}/spacewalkConfig.cmake INSTALL_DESTINATION ${SPACEWALK_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/spacewalkConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/spacewalkConfig.cmake
  ${CMAKE_BINARY_DIR}/spacewalkConfigVersion.cmake DESTINATION ${SPACEWALK_INSTALL_CMAKEDIR})

# ---- The pkg-config package: pkg-config --cflags --libs spacewalk (the geometry library, as
# spacewalk::spacewalk). Its prefix is found from where the .pc file lies, so the installed
# tree can be moved (and `cmake --install --prefix` can choose it late).
set(SPACEWALK_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH SPACEWALK_PC_TO_PREFIX /prefix/${SPACEWALK_PKGCONFIG_DIR} /prefix)
string(REGEX REPLACE "/$" "" SPACEWALK_PC_TO_PREFIX "${SPACEWALK_PC_TO_PREFIX}")
configure_file(cmake/spacewalk.pc.in ${CMAKE_BINARY_DIR}/spacewalk.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/spacewalk.pc DESTINATION ${SPACEWALK_PKGCONFIG_DIR})
