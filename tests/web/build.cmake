# The page built with emscripten (web/CMakeLists.txt) for the browser tests: configure,
# then build (incremental). -DSOURCE=web -DBUILD=folder -DOUT=page folder -DEMCMAKE=emcmake
set(ENV{NODE_PATH} /usr/share/nodejs)  # emscripten's JS optimizer requires acorn from there
execute_process(COMMAND ${EMCMAKE} ${CMAKE_COMMAND} -S ${SOURCE} -B ${BUILD}
                        -DCMAKE_BUILD_TYPE=Release -DSPACEWALK_WEB_OUT=${OUT}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the page failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD} -j 2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the page failed")
endif()
