// The renderer's programs and GL objects (renderer.hpp; what each part does is in the file
// named in detail/renderer_impl.hpp).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/detail/shaders.hpp>
#include <spacewalk/render/renderer.hpp>

#include <iterator>
#include <string>

namespace sw::render {

Renderer::Impl::Impl() {
  const std::string frag_head = std::string("#version 330 core\n") + glsl::kColormap;
  mesh_prog = detail::link_program(std::string(glsl::kPrelude) + glsl::kMeshVS, glsl::kMeshGS,
                                   frag_head + glsl::kMeshFS, "mesh");
  line_prog = detail::link_program(std::string(glsl::kPrelude) + glsl::kLineVS, glsl::kLineGS,
                                   frag_head + glsl::kLineFS, "lines");
}

Renderer::Impl::~Impl() {
  GLuint bufs[] = {pos_vbo,   tan_vbo,   col_vbo,   tri_ebo,   edge_ebo,  simplex_tbo, paths.vbo,
                   paths.cbo, paths.ebo, trail.vbo, trail.cbo, trail.ebo, lod_ebo,     near_ebo};
  glDeleteBuffers(GLsizei(std::size(bufs)), bufs);
  GLuint vaos[] = {vao, paths.vao, trail.vao};
  glDeleteVertexArrays(GLsizei(std::size(vaos)), vaos);
  if (simplex_tex) glDeleteTextures(1, &simplex_tex);
  glDeleteProgram(mesh_prog);
  glDeleteProgram(line_prog);
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  center_ = Vec::Zero(3);
}

Renderer::~Renderer() = default;

}  // namespace sw::render
