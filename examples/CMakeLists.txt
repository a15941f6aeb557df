# The numbered examples, each in C++ (NNN_name.cpp) and Python (NNN_name.py); every one is
# built and run by ctest, writing into <build>/examples/out. 102–104 draw with the headless
# renderer and need the GUI build.
set(SW_EXAMPLES 101_topology 102_geodesic 103_trefoil_family 104_walker_frames 105_holonomy)
set(SW_EXAMPLES_GUI 102_geodesic 103_trefoil_family 104_walker_frames)
set(SW_EXAMPLE_OUT ${CMAKE_BINARY_DIR}/examples/out)

foreach(ex ${SW_EXAMPLES})
  list(FIND SW_EXAMPLES_GUI ${ex} _gui)
  if(_gui GREATER -1 AND NOT SPACEWALK_BUILD_GUI)
    continue()
  endif()
  add_executable(${ex} ${ex}.cpp)
  set_target_properties(${ex} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  target_link_libraries(${ex} PRIVATE spacewalk)
  if(_gui GREATER -1)
    target_link_libraries(${ex} PRIVATE spacewalk_render)
  endif()
  if(SPACEWALK_BUILD_TESTS)
    # 101 and 105 take a mesh; the others an output folder.
    if(_gui GREATER -1)
      set(_args ${SW_EXAMPLE_OUT}/cpp --force)
    else()
      set(_args)
    endif()
    add_test(NAME example_${ex}_cpp COMMAND ${ex} ${_args})
    if(SPACEWALK_PYTHON_MODULE)
      if(_gui GREATER -1)
        set(_args ${SW_EXAMPLE_OUT}/python --force)
      endif()
      add_test(NAME example_${ex}_py
        COMMAND ${SPACEWALK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.py ${_args})
      set_tests_properties(example_${ex}_py PROPERTIES
        ENVIRONMENT "PYTHONPATH=${SPACEWALK_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
    endif()
  endif()
endforeach()
# 101 prints the genus of the torus: check the output says what the torus is.
if(SPACEWALK_BUILD_TESTS)
  set_tests_properties(example_101_topology_cpp PROPERTIES
    PASS_REGULAR_EXPRESSION "euler_characteristic +0\n.*genus +1")
  if(SPACEWALK_PYTHON_MODULE)
    set_tests_properties(example_101_topology_py PROPERTIES
      PASS_REGULAR_EXPRESSION "euler_characteristic +0\n.*genus +1")
  endif()
endif()
