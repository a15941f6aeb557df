// Paths and the trail: polylines in R^N uploaded as line strips (renderer.hpp, set_paths,
// set_trail).
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <fmt/format.h>

namespace sw::render {

void Renderer::Impl::upload_lines(detail::LineSet& ls, const std::vector<Polyline>& lines,
                                  const Vec& center) {
  if (!ls.vao) {
    glGenVertexArrays(1, &ls.vao);
    GLuint b[3];
    glGenBuffers(3, b);
    ls.vbo = b[0], ls.cbo = b[1], ls.ebo = b[2];
  }
  ls.N = lines.empty() ? (mesh ? N : 3) : lines.front().dimension;
  for (auto& l : lines)
    if (l.dimension != ls.N)
      throw ArgumentError(fmt::format("paths of mixed dimension ({} and {})", ls.N, l.dimension));
  const bool cpu = detail::blocks_for(ls.N) > detail::kMaxGpuBlocks;
  ls.blocks = cpu ? 1 : detail::blocks_for(ls.N);
  ls.ambient.clear();
  std::vector<float> col;
  std::vector<GLuint> idx;
  GLuint base = 0;
  for (auto& l : lines) {
    const size_t n = l.size();
    if (n < 2) continue;
    ls.ambient.insert(ls.ambient.end(), l.points.begin(), l.points.begin() + n * ls.N);
    for (size_t i = 0; i < n; ++i) {
      col.insert(col.end(), l.color.begin(), l.color.end());
      idx.push_back(base + GLuint(i));
    }
    idx.push_back(detail::kRestart);
    base += GLuint(n);
  }
  ls.npts = base;
  glBindVertexArray(ls.vao);
  glBindBuffer(GL_ARRAY_BUFFER, ls.vbo);
  Vec c = center.size() == ls.N ? center : Vec::Zero(ls.N);
  if (cpu) {
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(ls.npts) * 16, nullptr, GL_STREAM_DRAW);
  } else {
    auto data = detail::pack_blocks(ls.ambient.data(), ls.npts, ls.N, ls.blocks, c);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
  }
  detail::bind_blocks(ls.vbo, 0, ls.blocks);
  glBindBuffer(GL_ARRAY_BUFFER, ls.cbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(col.size() * sizeof(float)), col.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(12);
  glVertexAttribPointer(12, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ls.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * 4), idx.data(), GL_STATIC_DRAW);
  ls.count = GLsizei(idx.size());
  glBindVertexArray(0);
}

void Renderer::set_paths(const std::vector<Polyline>& paths) {
  impl_->path_lines = paths;
  const size_t n = paths.size();
  if (n > kDistinctPathColors)
    for (size_t i = 0; i < n; ++i) impl_->path_lines[i].color = path_index_color(i, n);
  impl_->upload_lines(impl_->paths, impl_->path_lines, center_);
}

void Renderer::set_trail(const Polyline& trail) {
  impl_->upload_lines(impl_->trail, {trail}, center_);
}

}  // namespace sw::render
