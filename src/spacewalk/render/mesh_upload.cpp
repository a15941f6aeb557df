// Uploading the mesh once: positions in vec4 blocks, colours, triangles, edges, per-simplex
// colours, and the tangent planes of smooth shading on first use (renderer.hpp).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sw::render {

using detail::bind_blocks;
using detail::blocks_for;
using detail::kMaxGpuBlocks;

void Renderer::set_mesh(const SimplicialComplex& c) {
  auto& m = *impl_;
  m.mesh = &c;
  m.N = c.ambient_dimension();
  m.K = c.simplex_dimension();
  m.cpu_path = blocks_for(m.N) > kMaxGpuBlocks;
  m.blocks = m.cpu_path ? 1 : blocks_for(m.N);
  m.tangents = false;
  m.tangent_ambient.clear();
  const Index nv = c.num_vertices();
  // Bounding sphere: centre of the bounding box, radius to the farthest vertex.
  center_ = Vec::Zero(m.N);
  radius_ = 1.0;
  if (nv > 0) {
    Vec lo = c.position(0), hi = c.position(0);
    for (Index v = 1; v < nv; ++v) {
      lo = lo.cwiseMin(c.position(v));
      hi = hi.cwiseMax(c.position(v));
    }
    center_ = 0.5 * (lo + hi);
    double r2 = 0;
    for (Index v = 0; v < nv; ++v) r2 = std::max(r2, (c.position(v) - center_).squaredNorm());
    radius_ = r2 > 0 ? std::sqrt(r2) : 1.0;
  }
  if (!m.vao) {
    glGenVertexArrays(1, &m.vao);
    GLuint b[5];
    glGenBuffers(5, b);
    m.pos_vbo = b[0], m.tan_vbo = b[1], m.col_vbo = b[2], m.tri_ebo = b[3], m.edge_ebo = b[4];
  }
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.pos_vbo);
  if (m.cpu_path) {
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(nv) * 16, nullptr, GL_STREAM_DRAW);
  } else {
    auto data = detail::pack_blocks(c.positions().data(), nv, m.N, m.blocks, center_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
  }
  bind_blocks(m.pos_vbo, 0, m.blocks);
  bind_blocks(m.tan_vbo, 4, 0);
  bind_blocks(m.tan_vbo, 8, 0);
  m.vertex_colors = c.vertex_colors().size() == size_t(nv) * 4 && nv > 0;
  if (m.vertex_colors) {
    glBindBuffer(GL_ARRAY_BUFFER, m.col_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(c.vertex_colors().size() * sizeof(float)),
                 c.vertex_colors().data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(12);
    glVertexAttribPointer(12, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
  } else {
    glDisableVertexAttribArray(12);
    glVertexAttrib4f(12, 1, 1, 1, 1);
  }
  // Triangles: the surface itself (K=2) or the four faces of every tetrahedron (K=3).
  const Index ns = c.num_simplices();
  std::vector<GLuint> tris;
  if (m.K == 2) {
    tris.assign(c.simplices().begin(), c.simplices().end());
  } else if (m.K == 3) {
    tris.reserve(size_t(ns) * 12);
    for (Index s = 0; s < ns; ++s) {
      auto t = c.simplex(s);
      for (auto& fv : detail::kTetFaces)
        for (int k : fv) tris.push_back(GLuint(t[k]));
    }
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.tri_ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(tris.size() * 4), tris.data(), GL_STATIC_DRAW);
  m.tri_count = GLsizei(tris.size());
  m.build_lod();
  m.tet_center.clear();
  m.tet_radius.clear();
  if (m.K == 3) {
    m.tet_center.resize(size_t(ns) * m.N);
    m.tet_radius.resize(size_t(ns));
    for (Index t = 0; t < ns; ++t) {
      auto tv = c.simplex(t);
      Vec cc = Vec::Zero(m.N);
      for (int i = 0; i < 4; ++i) cc += c.position(tv[i]);
      cc /= 4.0;
      double rr = 0;
      for (int i = 0; i < 4; ++i) rr = std::max(rr, (c.position(tv[i]) - cc).norm());
      cc -= center_;
      std::copy(cc.data(), cc.data() + m.N, &m.tet_center[size_t(t) * m.N]);
      m.tet_radius[size_t(t)] = rr;
    }
  }
  glBindVertexArray(m.vao);
  // Edges: the curve's segments in order (K=1, so segment s is at 2s), else unique edges.
  std::vector<GLuint> edges;
  if (m.K == 1) {
    edges.assign(c.simplices().begin(), c.simplices().end());
  } else {
    std::vector<std::uint64_t> keys;
    keys.reserve(size_t(ns) * (m.K == 2 ? 3 : 6));
    for (Index s = 0; s < ns; ++s) {
      auto t = c.simplex(s);
      for (int i = 0; i <= m.K; ++i)
        for (int j = i + 1; j <= m.K; ++j) {
          std::uint64_t a = std::uint32_t(t[i]), b = std::uint32_t(t[j]);
          keys.push_back(a < b ? (a << 32 | b) : (b << 32 | a));
        }
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    edges.reserve(keys.size() * 2);
    for (auto k : keys) edges.push_back(GLuint(k >> 32)), edges.push_back(GLuint(k & 0xFFFFFFFFu));
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.edge_ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(edges.size() * 4), edges.data(), GL_STATIC_DRAW);
  m.edge_count = GLsizei(edges.size());
  glBindVertexArray(0);
  // Per-simplex colours through a buffer texture indexed by gl_PrimitiveID.
  m.simplex_colors = c.simplex_colors().size() == size_t(ns) * 4 && ns > 0 && m.K >= 2;
  if (m.simplex_colors) {
    if (!m.simplex_tbo) glGenBuffers(1, &m.simplex_tbo), glGenTextures(1, &m.simplex_tex);
    glBindBuffer(GL_TEXTURE_BUFFER, m.simplex_tbo);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(c.simplex_colors().size() * sizeof(float)),
                 c.simplex_colors().data(), GL_STATIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, m.simplex_tex);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, m.simplex_tbo);
  }
}

const SimplicialComplex* Renderer::mesh() const {
  return impl_->mesh;
}

// The tangent plane per vertex is the one smooth control walks with (§4, walk::TangentField),
// so the shading and the walker's frame agree.
void Renderer::Impl::upload_tangents() {
  if (tangents || !mesh || K != 2) return;
  const Index nv = mesh->num_vertices();
  std::vector<double> tan(size_t(nv) * 2 * N, 0.0);
  {
    const walk::WalkMesh wm(*mesh);
    const walk::TangentField field(wm);
    for (Index v = 0; v < nv; ++v) {
      const Mat p = field.vertex_plane(v);
      for (int k = 0; k < N; ++k)
        tan[size_t(v) * 2 * N + k] = p(k, 0), tan[size_t(v) * 2 * N + N + k] = p(k, 1);
    }
  }
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, tan_vbo);
  if (cpu_path) {
    tangent_ambient = std::move(tan);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(nv) * 32, nullptr, GL_STREAM_DRAW);
    bind_blocks(tan_vbo, 4, 1, 0, 2);
    bind_blocks(tan_vbo, 8, 1, 4, 2);
  } else {
    // Layout per vertex: U blocks then V blocks (2·blocks vec4).
    std::vector<float> data(size_t(nv) * blocks * 8, 0.0f);
    for (Index v = 0; v < nv; ++v)
      for (int k = 0; k < N; ++k) {
        data[size_t(v) * blocks * 8 + k] = float(tan[size_t(v) * 2 * N + k]);
        data[size_t(v) * blocks * 8 + blocks * 4 + k] = float(tan[size_t(v) * 2 * N + N + k]);
      }
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    bind_blocks(tan_vbo, 4, blocks, 0, 2 * blocks);
    bind_blocks(tan_vbo, 8, blocks, size_t(blocks) * 4, 2 * blocks);
  }
  glBindVertexArray(0);
  tangents = true;
}

}  // namespace sw::render
