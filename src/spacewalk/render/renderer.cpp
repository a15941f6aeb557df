// The renderer's programs and GL objects (renderer.hpp; what each part does is in the file
// named in detail/renderer_impl.hpp).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/detail/shaders.hpp>
#include <spacewalk/render/renderer.hpp>

namespace sw::render {

using namespace detail;

Renderer::Impl::Impl() {
  mesh_prog = link_program(glsl::kMeshProgram);
  set_sampler(mesh_prog, "uPoints", kUnitPoints);
  set_sampler(mesh_prog, "uTangents", kUnitTangents);
  set_sampler(mesh_prog, "uVertexColors", kUnitColors);
  set_sampler(mesh_prog, "uSimplexColors", kUnitSimplex);
  set_sampler(mesh_prog, "uTris", kUnitRecords);
  line_prog = link_program(glsl::kLineProgram);
  set_sampler(line_prog, "uPoints", kUnitPoints);
  set_sampler(line_prog, "uPointColors", kUnitColors);
  set_sampler(line_prog, "uSegs", kUnitRecords);
  glUseProgram(0);
  glGenVertexArrays(1, &vao);
}

Renderer::Impl::~Impl() {
  for (GLuint b : {tri_index, coarse_index})
    if (b) glDeleteBuffers(1, &b);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(mesh_prog);
  glDeleteProgram(line_prog);
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  center_ = Vec::Zero(3);
}

Renderer::~Renderer() = default;

}  // namespace sw::render
