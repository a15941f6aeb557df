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
