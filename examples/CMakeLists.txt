# The numbered examples, each in C++ (NNN_name.cpp) and Python (NNN_name.py), one command line
# for all (example_support.hpp / .py): `NNN_name [MESH] [--out DIR] [--force]`. ctest runs
# each pair on its default mesh (test example_NNN_name): both must succeed, print the same
# text and write framed pictures (run_pair.cmake); the pictures go to
# <build>/examples/out/{cpp,python}. 102–104 draw with the headless renderer and need the GUI
# build.
set(SW_EXAMPLES 101_topology 102_geodesic 103_trefoil_family 104_walker_frames 105_holonomy)
set(SW_EXAMPLES_GUI 102_geodesic 103_trefoil_family 104_walker_frames)
set(SW_EXAMPLE_OUT ${CMAKE_BINARY_DIR}/examples/out)
# What each example's output must say (the mathematics, not earlier output): the torus has
# χ = 0 and genus 1; a geodesic of length 40 on the closed torus is walked in full; five
# geodesics are traced; the walker has walked 25 steps of |drag| = 0.0539 per frame; the
# holonomy equals the angle deficit.
set(SW_EXPECT_101_topology "euler_characteristic +0[^0-9].*genus +1[^0-9].*surface_type +.torus.")
set(SW_EXPECT_102_geodesic "^walked 40.000, [0-9]+ edges crossed, stopped: length")
set(SW_EXPECT_103_trefoil_family "^5 geodesics from face [0-9]+, [0-9]+ edges crossed")
set(SW_EXPECT_104_walker_frames "step 100: face [0-9]+, walked 5.39 ")
set(SW_EXPECT_105_holonomy "\\(equal\\)")

foreach(ex ${SW_EXAMPLES})
  list(FIND SW_EXAMPLES_GUI ${ex} _gui)
  if(_gui GREATER -1 AND NOT SPACEWALK_BUILD_GUI)
    continue()
  endif()
  add_executable(${ex} ${ex}.cpp)
  set_target_properties(${ex} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  target_link_libraries(${ex} PRIVATE spacewalk CLI11::CLI11)
  if(_gui GREATER -1)
    target_link_libraries(${ex} PRIVATE spacewalk_render)
  endif()
  if(SPACEWALK_BUILD_TESTS)
    set(_args -DCPP=$<TARGET_FILE:${ex}> "-DEXPECT=${SW_EXPECT_${ex}}")
    if(_gui GREATER -1)
      list(APPEND _args -DOUT=${SW_EXAMPLE_OUT} -DFRAMED=$<TARGET_FILE:png_framed>)
    endif()
    if(SPACEWALK_PYTHON_MODULE)
      list(APPEND _args -DPYTHON=${SPACEWALK_PYTHON} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/${ex}.py
           -DPYTHONPATH=${SPACEWALK_PYTHON_DIR})
    endif()
    add_test(NAME example_${ex} COMMAND ${CMAKE_COMMAND} ${_args}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_pair.cmake)
  endif()
endforeach()
