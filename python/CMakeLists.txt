# The Python module `spacewalk` (pybind11), built into <build>/python/ when Debian's pybind11
# and NumPy are present; otherwise skipped with a message. The interpreter is Debian's
# /usr/bin/python3 unless Python3_EXECUTABLE is given: NumPy and pytest are Debian packages.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _sw_numpy
    OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR NOT _sw_numpy EQUAL 0)
  message(STATUS "spacewalk: Python module skipped (needs python3-dev, pybind11-dev and "
                 "python3-numpy for ${Python3_EXECUTABLE}; scripts/install-deps.sh installs them)")
  set(SPACEWALK_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()

set(SPACEWALK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
file(GLOB PY_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(spacewalk_python MODULE NO_EXTRAS ${PY_SRC})
set_target_properties(spacewalk_python PROPERTIES OUTPUT_NAME spacewalk
  LIBRARY_OUTPUT_DIRECTORY ${SPACEWALK_PYTHON_DIR})
target_link_libraries(spacewalk_python PRIVATE spacewalk)
if(SPACEWALK_BUILD_GUI)
  target_link_libraries(spacewalk_python PRIVATE spacewalk_render)
  target_compile_definitions(spacewalk_python PRIVATE SPACEWALK_HAVE_GUI=1)
endif()
target_compile_definitions(spacewalk_python PRIVATE VERSION_INFO="${PROJECT_VERSION}")

# `cmake --install` puts the module in the prefix's Python path: PREFIX/lib/python3.X/
# site-packages (import it with PYTHONPATH=that folder), or Debian's PREFIX/lib/python3.X/
# dist-packages where the interpreter already searches there (/usr/local). Relative to the
# prefix, so `cmake --install --prefix` may choose it late.
if(NOT SPACEWALK_INSTALL_PYTHONDIR)
  set(_sw_pydir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sys; print(int('${CMAKE_INSTALL_PREFIX}/${_sw_pydir}/dist-packages' in sys.path))"
    OUTPUT_VARIABLE _sw_dist OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_sw_dist STREQUAL "1")
    set(_sw_pydir ${_sw_pydir}/dist-packages)
  else()
    set(_sw_pydir ${_sw_pydir}/site-packages)
  endif()
  set(SPACEWALK_INSTALL_PYTHONDIR ${_sw_pydir} CACHE STRING
    "Where `cmake --install` puts the Python module, relative to the prefix")
endif()
install(TARGETS spacewalk_python LIBRARY DESTINATION ${SPACEWALK_INSTALL_PYTHONDIR})

set(SPACEWALK_PYTHON_MODULE ON PARENT_SCOPE)
set(SPACEWALK_INSTALL_PYTHONDIR ${SPACEWALK_INSTALL_PYTHONDIR} PARENT_SCOPE)
set(SPACEWALK_PYTHON_DIR ${SPACEWALK_PYTHON_DIR} PARENT_SCOPE)
set(SPACEWALK_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)

# The pytest suite (tests/python) as one ctest test. pytest exits 5 when it collects no test,
# which ctest counts as a failure like any other non-zero exit.
if(SPACEWALK_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _sw_pytest
    OUTPUT_QUIET ERROR_QUIET)
  if(NOT _sw_pytest EQUAL 0)
    message(STATUS "spacewalk: Python tests skipped (python3-pytest missing)")
  else()
    add_test(NAME python_pytest
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_SOURCE_DIR}/tests/python)
    set_tests_properties(python_pytest PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${SPACEWALK_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;SPACEWALK_BIN=$<TARGET_FILE:spacewalk_cli>;SPACEWALK_GUI=$<BOOL:${SPACEWALK_BUILD_GUI}>")
  endif()
endif()
