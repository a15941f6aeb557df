# One library per layer; dependencies run one way:
#   core <- mesh <- {io, shapes, walk} <- render <- app ; the CLI uses all but app.
# Each module's sources are globbed so modules can grow without touching this file.
function(sw_module_sources out dir)
  file(GLOB_RECURSE _s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/${dir}/*.cpp)
  set(${out} ${_s} PARENT_SCOPE)
endfunction()

sw_module_sources(CORE_SRC core)
sw_module_sources(MESH_SRC mesh)
sw_module_sources(IO_SRC io)
sw_module_sources(SHAPES_SRC shapes)
sw_module_sources(WALK_SRC walk)

# The geometry library: no OpenGL below this line.
add_library(spacewalk ${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/open.cpp ${CORE_SRC} ${MESH_SRC} ${IO_SRC} ${SHAPES_SRC} ${WALK_SRC})
target_include_directories(spacewalk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(spacewalk PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
# Scalar fields (io/field.cpp): PNG through stb_image (libstb), NRRD gzip through zlib.
find_package(ZLIB REQUIRED)
target_link_libraries(spacewalk PRIVATE stb ZLIB::ZLIB)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/spacewalk/io/field.cpp PROPERTIES
                            INCLUDE_DIRECTORIES /usr/include/stb)

if(SPACEWALK_BUILD_GUI)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  sw_module_sources(RENDER_SRC render)
  sw_module_sources(APP_SRC app)
  add_library(spacewalk_render ${RENDER_SRC})
  target_link_libraries(spacewalk_render PUBLIC spacewalk PkgConfig::EPOXY PkgConfig::EGL stb)
  target_include_directories(spacewalk_render PUBLIC /usr/include/stb)
  add_library(spacewalk_app ${APP_SRC})
  target_link_libraries(spacewalk_app PUBLIC spacewalk_render PkgConfig::GLFW PkgConfig::IMGUI)
endif()

file(GLOB CLI_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(spacewalk_cli ${CLI_SRC})
set_target_properties(spacewalk_cli PROPERTIES OUTPUT_NAME spacewalk RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(spacewalk_cli PRIVATE spacewalk CLI11::CLI11)
if(SPACEWALK_BUILD_GUI)
  file(GLOB CLI_GUI_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/gui/*.cpp)
  target_sources(spacewalk_cli PRIVATE ${CLI_GUI_SRC})
  target_link_libraries(spacewalk_cli PRIVATE spacewalk_app)
  target_compile_definitions(spacewalk_cli PRIVATE SPACEWALK_HAVE_GUI=1)
endif()
