# cmake -DBUILD_DIR=... -DPREFIX=... -DSOURCE=... -DSRC=<repo>/src -DVERSION=X.Y.Z
#       -DWITH_GUI=ON|OFF -DCXX=c++ -DPKG_CONFIG=pkg-config [-DPYTHON=python3 -DPYTHONDIR=lib/...]
#       [-DLAUNCHER=ccache] -P run.cmake
# Installs the build into PREFIX (emptied first); checks that the include tree holds exactly
# the public headers; builds and runs the consumer with CMake (find_package) and with
# pkg-config, neither setting a C++ standard; imports the installed Python module from the
# prefix; and checks that every version the package states is VERSION. Any failure fails.
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "install test: `${cmd}` failed (${rc})")
  endif()
endfunction()
# Run a command and return its standard output, stripped.
function(output_of var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "install test: `${cmd}` failed (${rc})")
  endif()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()
function(expect_equal what got want)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "install test: ${what} is '${got}', expected '${want}'")
  endif()
  message(STATUS "install test: ${what} = ${got}")
endfunction()

file(REMOVE_RECURSE ${PREFIX})
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
foreach(f include/spacewalk/spacewalk.hpp include/spacewalk/version.hpp bin/spacewalk)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "install test: ${PREFIX}/${f} was not installed")
  endif()
endforeach()

# The include tree: every public header of the source (outside detail/; render/ and app/
# only with the GUI) and nothing else.
file(GLOB_RECURSE _installed RELATIVE ${PREFIX}/include ${PREFIX}/include/*)
file(GLOB_RECURSE _public RELATIVE ${SRC} ${SRC}/spacewalk/*.hpp)
list(FILTER _public EXCLUDE REGEX "/detail/")
if(NOT WITH_GUI)
  list(FILTER _public EXCLUDE REGEX "^spacewalk/(render|app)/")
endif()
list(APPEND _public spacewalk/version.hpp)
list(SORT _installed)
list(SORT _public)
if(NOT _installed STREQUAL _public)
  set(_extra ${_installed})
  list(REMOVE_ITEM _extra ${_public})
  set(_missing ${_public})
  list(REMOVE_ITEM _missing ${_installed})
  message(FATAL_ERROR "install test: include tree differs from the public headers; "
                      "installed but internal: ${_extra}; public but not installed: ${_missing}")
endif()
list(LENGTH _installed _n)
message(STATUS "install test: ${_n} public headers installed, none internal")

set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
step(${CMAKE_COMMAND} -S ${SOURCE} -B ${PREFIX}/consumer-build -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_CXX_COMPILER=${CXX} -DWITH_GUI=${WITH_GUI} ${launcher})
step(${CMAKE_COMMAND} --build ${PREFIX}/consumer-build -j2)
step(${PREFIX}/consumer-build/consumer)
if(WITH_GUI)
  step(${PREFIX}/consumer-build/consumer_render)
endif()

# pkg-config: the same program, compiled and linked with nothing but what the .pc file says.
file(GLOB_RECURSE _pc ${PREFIX}/*/spacewalk.pc)
if(NOT _pc)
  message(FATAL_ERROR "install test: no spacewalk.pc under ${PREFIX}")
endif()
get_filename_component(_pcdir ${_pc} DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${_pcdir})
output_of(_pcversion ${PKG_CONFIG} --modversion spacewalk)
expect_equal("pkg-config --modversion spacewalk" "${_pcversion}" "${VERSION}")
output_of(_flags ${PKG_CONFIG} --cflags --libs spacewalk)
separate_arguments(_flags UNIX_COMMAND "${_flags}")
step(${LAUNCHER} ${CXX} -O1 -DPACKAGE_VERSION="${_pcversion}" ${SOURCE}/main.cpp ${_flags}
     -o ${PREFIX}/consumer-build/consumer_pkgconfig)
step(${PREFIX}/consumer-build/consumer_pkgconfig)

# The tool and the Python module.
output_of(_cli ${PREFIX}/bin/spacewalk --version)
expect_equal("spacewalk --version" "${_cli}" "spacewalk ${VERSION}")
if(PYTHON)
  if(NOT EXISTS ${PREFIX}/${PYTHONDIR})
    message(FATAL_ERROR "install test: the Python module was not installed in ${PREFIX}/${PYTHONDIR}")
  endif()
  set(ENV{PYTHONPATH} ${PREFIX}/${PYTHONDIR})
  set(ENV{PYTHONDONTWRITEBYTECODE} 1)
  step(${PYTHON} ${SOURCE}/consumer.py ${PREFIX} ${VERSION})
endif()
