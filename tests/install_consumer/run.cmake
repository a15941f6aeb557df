# cmake -DBUILD_DIR=... -DPREFIX=... -DSOURCE=... -DWITH_GUI=ON|OFF [-DLAUNCHER=ccache] -P run.cmake
# Installs the build into PREFIX (emptied first), then configures, builds and runs the
# consumer project against it; any failing step fails the test.
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "install test: `${cmd}` failed (${rc})")
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX})
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
foreach(f include/spacewalk/open.hpp include/spacewalk/version.hpp bin/spacewalk
          lib/cmake/spacewalk/spacewalkConfig.cmake lib/cmake/spacewalk/spacewalkConfigVersion.cmake)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "install test: ${PREFIX}/${f} was not installed")
  endif()
endforeach()
set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
step(${CMAKE_COMMAND} -S ${SOURCE} -B ${PREFIX}/consumer-build -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_PREFIX_PATH=${PREFIX} -DWITH_GUI=${WITH_GUI} ${launcher})
step(${CMAKE_COMMAND} --build ${PREFIX}/consumer-build -j2)
step(${PREFIX}/consumer-build/consumer)
if(WITH_GUI)
  step(${PREFIX}/consumer-build/consumer_render)
endif()
step(${PREFIX}/bin/spacewalk --version)
