# The page (docs/web.md): the geometry layers, the viewer's session and a thin embind front
# end compiled with emscripten into spacewalk.js + spacewalk.wasm, beside index.html and
# page.js. Its own project, configured by `./dev web` through emcmake (Debian's emscripten).
cmake_minimum_required(VERSION 3.25)
project(spacewalk_web LANGUAGES CXX C)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ is built with emscripten: emcmake cmake -S web -B BUILD (./dev web)")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(SPACEWALK_CCACHE ccache)
if(SPACEWALK_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SPACEWALK_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${SPACEWALK_CCACHE})
endif()

get_filename_component(SW_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(SW_SRC ${SW_ROOT}/src/spacewalk)
set(SPACEWALK_WEB_OUT "${SW_ROOT}/out/web" CACHE PATH "Where the page's files are written")

# The header-only libraries come from Debian's /usr/include, which also holds glibc's headers:
# only their folders are linked into the build's include folder, so emscripten's libc wins.
set(SW_THIRD ${CMAKE_BINARY_DIR}/third_party)
file(MAKE_DIRECTORY ${SW_THIRD})
foreach(dir nlohmann fmt stb)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} is missing (scripts/install-deps.sh installs it)")
  endif()
  file(CREATE_LINK /usr/include/${dir} ${SW_THIRD}/${dir} SYMBOLIC)
endforeach()
# Eigen's SSE path includes <mmintrin.h> (MMX), which emscripten's SSE headers do not provide
# and Eigen does not use: an empty one here keeps clang's x86-only header out.
file(WRITE ${SW_THIRD}/mmintrin.h "#pragma once\n")
if(NOT EXISTS /usr/include/eigen3/Eigen)
  message(FATAL_ERROR "/usr/include/eigen3 is missing (libeigen3-dev)")
endif()

# The layers the page runs: geometry (core ← mesh ← {io, shapes, walk}, open.cpp), the
# renderer, and the session itself (app/session*.cpp,
# the view state and the script words), which the viewer and `spacewalk walk` also run.
set(SW_SOURCES)
foreach(dir core mesh io shapes walk)
  file(GLOB_RECURSE _s CONFIGURE_DEPENDS ${SW_SRC}/${dir}/*.cpp)
  list(APPEND SW_SOURCES ${_s})
endforeach()
# render draws into the page's WebGL2 context (GLSL ES 3.00; render/detail/gl.hpp picks the
# GLES3 headers); only its EGL context is for the desktop.
file(GLOB _render CONFIGURE_DEPENDS ${SW_SRC}/render/*.cpp)
list(FILTER _render EXCLUDE REGEX "/egl_context\\.cpp$")
list(APPEND SW_SOURCES ${SW_SRC}/open.cpp ${_render}
  ${SW_SRC}/app/session.cpp ${SW_SRC}/app/view_state.cpp ${SW_SRC}/app/script.cpp
  ${SW_SRC}/app/script_runner.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stb_image.c)

configure_file(${SW_ROOT}/cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/spacewalk/version.hpp @ONLY)

add_executable(spacewalk_web ${SW_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/bindings.cpp)
set_target_properties(spacewalk_web PROPERTIES OUTPUT_NAME spacewalk SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY ${SPACEWALK_WEB_OUT})
target_include_directories(spacewalk_web PRIVATE ${SW_ROOT}/src ${CMAKE_BINARY_DIR}/generated
  /usr/include/eigen3 ${SW_THIRD} ${SW_THIRD}/stb)
# No zlib and no tinyxml2 on the web (emscripten's ports download them): gzip NRRD and VTK
# XML files are refused with one line (io/field.cpp, io/vtu.cpp).
target_compile_definitions(spacewalk_web PRIVATE FMT_HEADER_ONLY SPACEWALK_NO_ZLIB=1
  SPACEWALK_NO_TINYXML2=1 EIGEN_MPL2_ONLY)
# WebAssembly's own exceptions (emscripten's cache ships libc++ and libc++abi built for them):
# the JavaScript emulation would leave the module through an invoke_* trampoline at every call
# that may throw, the walk's inner calls included.
set(SW_EXCEPTIONS -fwasm-exceptions)
# The same arithmetic as the native build (core/math.hpp): no contraction, and Eigen's SSE2
# code path (emscripten maps SSE2 onto WebAssembly SIMD), so sums run in the same order. Eigen
# writes x86 inline asm for GCC before 6.3 (pmin/pmax) and from 6.0 (GEBP register hints);
# clang's GCC version 5.13 falls in neither, and WebAssembly has no x86 asm.
target_compile_options(spacewalk_web PRIVATE ${SW_EXCEPTIONS} -Wall -Wno-unused-parameter
  -ffp-contract=off -msimd128 -msse2 -fgnuc-version=5.13)
target_link_options(spacewalk_web PRIVATE ${SW_EXCEPTIONS} --bind -sALLOW_MEMORY_GROWTH=1
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sMODULARIZE=1 -sEXPORT_NAME=createSpacewalk
  -sENVIRONMENT=web)

# The page's static files beside the module.
foreach(f index.html page.js page.css)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${f} ${SPACEWALK_WEB_OUT}/${f} COPYONLY)
endforeach()
