# One library per layer; dependencies run one way:
#   core <- mesh <- {io, shapes, walk} <- {haptics, render} <- app ; the CLI uses all but app.
# Each layer links only the layers below it (PUBLIC), so a layer that calls into a layer above
# it fails to link. Each module's sources are globbed so modules can grow without touching
# this file.
function(sw_module_sources out dir)
  file(GLOB_RECURSE _s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/${dir}/*.cpp)
  set(${out} ${_s} PARENT_SCOPE)
endfunction()

# sw_layer(NAME DIR LINKS...): library spacewalk_NAME from spacewalk/DIR/*.cpp, exported as
# spacewalk::NAME, linking LINKS publicly. Position-independent: the layers below app also go
# into the Python extension module (a shared object).
function(sw_layer name dir)
  sw_module_sources(_src ${dir})
  add_library(spacewalk_${name} ${_src})
  add_library(spacewalk::${name} ALIAS spacewalk_${name})
  sw_library_properties(spacewalk_${name} ${name})
  target_link_libraries(spacewalk_${name} PUBLIC ${ARGN})
endfunction()

# What every exported library carries: its exported name, C++20 for whoever links it (the
# headers use std::span and concepts), position-independent code.
function(sw_library_properties target export_name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name}
    POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

# stb (Debian libstb: stb_image, stb_image_write, stb_truetype, stb_easy_font) through its
# pkg-config file, so its include folder is found rather than written here.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# ---- The geometry layers: no OpenGL below this line. -------------------------------------
sw_layer(core core Eigen3::Eigen fmt::fmt Threads::Threads)
target_include_directories(spacewalk_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
sw_layer(mesh mesh spacewalk_core)
sw_layer(io io spacewalk_mesh nlohmann_json::nlohmann_json)
# Scalar fields (io/field.cpp): PNG through stb_image (libstb), NRRD gzip through zlib;
# VTK XML meshes (io/vtu.cpp): tinyxml2, zlib-compressed arrays.
find_package(ZLIB REQUIRED)
find_package(tinyxml2 REQUIRED)
target_link_libraries(spacewalk_io PRIVATE PkgConfig::STB ZLIB::ZLIB tinyxml2::tinyxml2)
sw_layer(shapes shapes spacewalk_mesh nlohmann_json::nlohmann_json)
sw_layer(walk walk spacewalk_mesh nlohmann_json::nlohmann_json)

# The umbrella: open_mesh (a file or a built-in shape, so above io and shapes) plus every
# geometry layer, for `target_link_libraries(... spacewalk)`.
add_library(spacewalk ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/open.cpp)
add_library(spacewalk::spacewalk ALIAS spacewalk)
sw_library_properties(spacewalk spacewalk)
target_link_libraries(spacewalk PUBLIC spacewalk_core spacewalk_mesh spacewalk_io spacewalk_shapes
  spacewalk_walk)

# ---- haptics: force model, servo loop, devices (SDL2 force feedback, libspnav); no OpenGL. ----
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)  # the Debian libspnav.a speaks X11 too
# libspnav has no pkg-config file: found here, linked by name (the installed package's
# consumers get -lspnav, not this machine's path).
find_library(SPNAV_LIBRARY spnav REQUIRED)
sw_layer(haptics haptics spacewalk)
target_link_libraries(spacewalk_haptics PRIVATE PkgConfig::SDL2 spnav PkgConfig::X11)

set(SPACEWALK_EXPORTED_TARGETS spacewalk_core spacewalk_mesh spacewalk_io spacewalk_shapes
  spacewalk_walk spacewalk spacewalk_haptics)

# ---- GUI layers (OpenGL): the `GUI` component of the installed package. --------------------
if(SPACEWALK_BUILD_GUI)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  sw_module_sources(RENDER_SRC render)
  sw_module_sources(APP_SRC app)
  add_library(spacewalk_render ${RENDER_SRC})
  add_library(spacewalk::render ALIAS spacewalk_render)
  sw_library_properties(spacewalk_render render)
  target_link_libraries(spacewalk_render PUBLIC spacewalk PkgConfig::EPOXY PkgConfig::EGL)
  target_link_libraries(spacewalk_render PRIVATE PkgConfig::STB)
  add_library(spacewalk_app ${APP_SRC})
  add_library(spacewalk::app ALIAS spacewalk_app)
  sw_library_properties(spacewalk_app app)
  target_link_libraries(spacewalk_app PUBLIC spacewalk_render spacewalk_haptics PkgConfig::GLFW
    PkgConfig::IMGUI)
  set(SPACEWALK_GUI_TARGETS spacewalk_render spacewalk_app)
endif()

file(GLOB CLI_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(spacewalk_cli ${CLI_SRC})
set_target_properties(spacewalk_cli PROPERTIES OUTPUT_NAME spacewalk RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(spacewalk_cli PRIVATE spacewalk spacewalk_haptics CLI11::CLI11)
if(SPACEWALK_BUILD_GUI)
  file(GLOB CLI_GUI_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/gui/*.cpp)
  target_sources(spacewalk_cli PRIVATE ${CLI_GUI_SRC})
  target_link_libraries(spacewalk_cli PRIVATE spacewalk_app)
  target_compile_definitions(spacewalk_cli PRIVATE SPACEWALK_HAVE_GUI=1)
endif()

# ---- Install: public headers, libraries, the tool; the CMake and pkg-config packages are
# written by the top-level CMakeLists.txt. Public headers are every header outside a detail/
# folder (scripts/check-layers.py checks that none of them includes a detail/ header); the
# GUI layers' headers only come with the GUI libraries.
foreach(dir core mesh io shapes walk haptics)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/${dir}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spacewalk FILES_MATCHING PATTERN "*.hpp"
    PATTERN detail EXCLUDE)
endforeach()
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/spacewalk.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/open.hpp
  ${CMAKE_BINARY_DIR}/generated/spacewalk/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spacewalk)
install(TARGETS ${SPACEWALK_EXPORTED_TARGETS} EXPORT spacewalkTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT spacewalkTargets NAMESPACE spacewalk:: FILE spacewalkTargets.cmake
  DESTINATION ${SPACEWALK_INSTALL_CMAKEDIR})
if(SPACEWALK_BUILD_GUI)
  foreach(dir render app)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/${dir}
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spacewalk FILES_MATCHING PATTERN "*.hpp"
      PATTERN detail EXCLUDE)
  endforeach()
  install(TARGETS ${SPACEWALK_GUI_TARGETS} EXPORT spacewalkGuiTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT spacewalkGuiTargets NAMESPACE spacewalk:: FILE spacewalkGuiTargets.cmake
    DESTINATION ${SPACEWALK_INSTALL_CMAKEDIR})
endif()
install(TARGETS spacewalk_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# fuzz/ instruments every geometry layer.
set(SPACEWALK_EXPORTED_TARGETS ${SPACEWALK_EXPORTED_TARGETS} PARENT_SCOPE)
