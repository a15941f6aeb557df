find_package(GTest REQUIRED)
include(GoogleTest)
# One test executable per module test file (test_<module>*.cpp); GUI tests only with the GUI.
file(GLOB TEST_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TEST_SRC})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_(render|viewer|app)" AND NOT SPACEWALK_BUILD_GUI)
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
    SPACEWALK_SHARED_DATA="${SPACEWALK_SHARED_DATA}"
    SPACEWALK_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SPACEWALK_BIN="$<TARGET_FILE:spacewalk_cli>")
  add_dependencies(${name} spacewalk_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The installed package: install into a temporary prefix, then build and run a consumer
# project with find_package(spacewalk CONFIG) against it. Not in an ASan build: the consumer
# is an ordinary, uninstrumented program.
if(NOT SPACEWALK_SANITIZE)
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
            -DWITH_GUI=$<IF:$<BOOL:${SPACEWALK_BUILD_GUI}>,ON,OFF>
            -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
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
