find_package(GTest REQUIRED)
include(GoogleTest)
# One test executable per module test file (test_<module>*.cpp); GUI tests only with the GUI.
# The suite reads only files of the repository; test_io_shared.cpp, about an outside collection
# of meshes, is built only when SPACEWALK_SHARED_DATA names one (top-level CMakeLists.txt).
file(GLOB TEST_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TEST_SRC})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_(render|viewer|app)" AND NOT SPACEWALK_BUILD_GUI)
    continue()
  endif()
  if(name STREQUAL "test_io_shared" AND NOT SPACEWALK_SHARED_DATA)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE spacewalk GTest::gtest GTest::gtest_main)
  if(name MATCHES "^test_(render|viewer|app)")
    target_link_libraries(${name} PRIVATE spacewalk_app)
  endif()
  if(name MATCHES "^test_haptics")
    target_link_libraries(${name} PRIVATE spacewalk_haptics)
  endif()
  target_compile_definitions(${name} PRIVATE
    SPACEWALK_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SPACEWALK_BIN="$<TARGET_FILE:spacewalk_cli>")
  if(name STREQUAL "test_io_shared")
    target_compile_definitions(${name} PRIVATE SPACEWALK_SHARED_DATA="${SPACEWALK_SHARED_DATA}")
  endif()
  add_dependencies(${name} spacewalk_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The examples' pictures must be framed (examples/run_pair.cmake runs this on them).
if(SPACEWALK_BUILD_GUI)
  add_executable(png_framed png_framed.cpp)
  target_link_libraries(png_framed PRIVATE spacewalk_render)
endif()

# The layer rules (scripts/check-layers.py, also `./dev check-layers`) on the sources, and the
# checker's own test: each rule reports a tree that breaks it.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME check_layers
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME check_layers_self_test
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py --self-test)

# The installed package: install into a temporary prefix, then build and run a consumer
# project with find_package(spacewalk CONFIG) and one with pkg-config against it, and import
# the installed Python module from there. Not in an ASan build: the consumers are ordinary,
# uninstrumented programs.
if(NOT SPACEWALK_SANITIZE)
  find_program(SPACEWALK_PKG_CONFIG NAMES pkg-config pkgconf REQUIRED)
  set(_py_args)
  if(SPACEWALK_PYTHON_MODULE)
    set(_py_args -DPYTHON=${SPACEWALK_PYTHON} -DPYTHONDIR=${SPACEWALK_INSTALL_PYTHONDIR})
  endif()
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
            -DSRC=${PROJECT_SOURCE_DIR}/src -DVERSION=${PROJECT_VERSION}
            -DWITH_GUI=$<IF:$<BOOL:${SPACEWALK_BUILD_GUI}>,ON,OFF>
            -DCXX=${CMAKE_CXX_COMPILER} -DPKG_CONFIG=${SPACEWALK_PKG_CONFIG}
            -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} ${_py_args}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)
endif()

# Round trips of the mesh formats against meshio (tests/meshio): spacewalk reads what meshio
# writes, meshio reads what spacewalk writes. Debian's python3-meshio and python3-pytest for
# /usr/bin/python3 (scripts/install-deps.sh installs both).
set(SPACEWALK_MESHIO_PYTHON /usr/bin/python3)
execute_process(COMMAND ${SPACEWALK_MESHIO_PYTHON} -c "import meshio, pytest, numpy"
  RESULT_VARIABLE _sw_meshio OUTPUT_QUIET ERROR_QUIET)
if(_sw_meshio EQUAL 0)
  add_test(NAME meshio_roundtrip
    COMMAND ${SPACEWALK_MESHIO_PYTHON} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/meshio)
  set_tests_properties(meshio_roundtrip PROPERTIES TIMEOUT 900
    ENVIRONMENT "SPACEWALK_BIN=$<TARGET_FILE:spacewalk_cli>;PYTHONDONTWRITEBYTECODE=1")
else()
  message(STATUS "spacewalk: meshio round trips skipped (needs python3-meshio and python3-pytest "
                 "for ${SPACEWALK_MESHIO_PYTHON})")
endif()

# The page (web/, docs/web.md) in headless Chromium through selenium (tests/web/test_page.py),
# when Debian's emscripten, chromium, chromium-driver and python3-selenium are installed
# (scripts/install-deps.sh installs them). The fixture web_build builds the page with
# emscripten into build/web (its own CMake project, as `./dev web` does; a first build takes
# as long as the library's); each test then opens it in a fresh browser and compares it with
# the CLI built here.
find_program(SPACEWALK_EMCMAKE emcmake)
find_program(SPACEWALK_CHROMIUM chromium)
find_program(SPACEWALK_CHROMEDRIVER chromedriver)
execute_process(COMMAND /usr/bin/python3 -c "import selenium"
  RESULT_VARIABLE _sw_selenium OUTPUT_QUIET ERROR_QUIET)
if(SPACEWALK_EMCMAKE AND SPACEWALK_CHROMIUM AND SPACEWALK_CHROMEDRIVER AND _sw_selenium EQUAL 0
   AND NOT SPACEWALK_SANITIZE)
  set(SPACEWALK_WEB_BUILD ${CMAKE_BINARY_DIR}/web-build CACHE PATH
    "Build folder of the page for the browser tests (an existing ./dev web folder may be named)")
  set(SPACEWALK_WEB_OUT ${CMAKE_BINARY_DIR}/web CACHE PATH "Where the browser tests build the page")
  set(_web_out ${SPACEWALK_WEB_OUT})
  add_test(NAME web_build
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/web -DBUILD=${SPACEWALK_WEB_BUILD}
            -DOUT=${_web_out} -DEMCMAKE=${SPACEWALK_EMCMAKE} -P ${CMAKE_CURRENT_SOURCE_DIR}/web/build.cmake)
  set_tests_properties(web_build PROPERTIES FIXTURES_SETUP web TIMEOUT 3600)
  foreach(t loads drag trace link link_to_file bad_input)
    add_test(NAME web_${t}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web/test_page.py ${_web_out}
              $<TARGET_FILE:spacewalk_cli> ${t})
    set_tests_properties(web_${t} PROPERTIES FIXTURES_REQUIRED web TIMEOUT 600
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  endforeach()
else()
  message(STATUS "spacewalk: the page's browser tests skipped (need emscripten, chromium, "
                 "chromium-driver and python3-selenium)")
endif()
