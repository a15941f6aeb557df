// Uploading the mesh once into data textures: positions in vec4 blocks, colours, triangle and
// edge records, per-simplex colours, and the tangent planes of smooth shading on first use
// (renderer.hpp).
#include <spacewalk/mesh/bounds.hpp>
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace sw::render {

using detail::blocks_for;
using detail::kMaxGpuBlocks;

void Renderer::set_mesh(const SimplicialComplex& c) {
  set_mesh(c, bounding_sphere(c));
}

void Renderer::set_mesh(const SimplicialComplex& c, const BoundingSphere& bounds) {
  auto& m = *impl_;
  m.mesh = &c;
  ++m.mesh_uploads;
  m.N = c.ambient_dimension();
  m.K = c.simplex_dimension();
  m.cpu_path = blocks_for(m.N) > kMaxGpuBlocks;
  m.blocks = m.cpu_path ? 1 : blocks_for(m.N);
  m.tangents = false;
  m.tangent_ambient.clear();
  const Index nv = c.num_vertices();
  center_ = bounds.center;
  radius_ = bounds.radius;
  // Positions: filled by the CPU fallback each frame, else once here.
  if (m.cpu_path)
    m.positions.upload(std::vector<float>(size_t(nv) * 4, 0.0f));
  else
    m.positions.upload(detail::pack_blocks(c.positions().data(), nv, m.N, m.blocks, center_));
  m.vertex_colors = c.vertex_colors().size() == size_t(nv) * 4 && nv > 0;
  if (m.vertex_colors) m.vertex_color_tex.upload(c.vertex_colors());
  // Triangle records: the surface itself (K=2) or the four faces of every tetrahedron (K=3),
  // each with its simplex.
  const Index ns = c.num_simplices();
  std::vector<std::int32_t> tris;
  m.simplex_slot.clear();
  if (m.K >= 2) {
    tris.reserve(size_t(ns) * (m.K == 3 ? 16 : 4));
    m.simplex_slot.resize(size_t(ns));
    std::vector<Index> order(static_cast<size_t>(ns));
    std::iota(order.begin(), order.end(), Index(0));
    const bool culled = size_t(ns) * (m.K == 3 ? 4 : 1) >= size_t(m.kCulledRecords);
    if (culled) order = detail::spatial_order(c, center_, radius_);
    for (size_t k = 0; k < order.size(); ++k) {
      m.simplex_slot[size_t(order[k])] = std::int32_t(k);
      detail::append_triangle_records(c, order[k], tris);
    }
  }
  m.tris.upload(tris);
  m.tri_count = GLsizei(tris.size() / 4);
  if (m.K == 2) m.index_bytes += m.upload_index(m.tri_index, tris);
  m.chunk_center.clear();
  m.chunk_radius.clear();
  if (m.tri_count >= m.kCulledRecords) m.build_chunks(tris, center_, radius_);
  m.build_coarse(tris);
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
  m.edges_ready = false;
  m.edge_count = 0;
  if (m.K == 1) m.upload_edges();
  // Per-simplex colours, fetched by the simplex index of each triangle record.
  m.simplex_colors = c.simplex_colors().size() == size_t(ns) * 4 && ns > 0 && m.K >= 2;
  if (m.simplex_colors) m.simplex_color_tex.upload(c.simplex_colors());
}

const SimplicialComplex* Renderer::mesh() const {
  return impl_->mesh;
}

Renderer::UploadStats Renderer::upload_stats() const {
  const auto& m = *impl_;
  UploadStats u;
  u.mesh_uploads = m.mesh_uploads;
  for (const detail::DataTexture* t :
       {&m.positions, &m.tangent_tex, &m.vertex_color_tex, &m.simplex_color_tex, &m.tris, &m.edges,
        &m.lod_tris, &m.near_tris, &m.coarse_tris})
    u.mesh_bytes += t->bytes_uploaded();
  u.mesh_bytes += m.index_bytes;
  for (const detail::LineSet* ls : {&m.paths, &m.trail})
    for (const detail::DataTexture* t : {&ls->points, &ls->colors, &ls->segs})
      u.line_bytes += t->bytes_uploaded();
  return u;
}

size_t Renderer::Impl::upload_index(GLuint& buffer, const std::vector<std::int32_t>& records) {
  const size_t n = records.size() / 4;
  std::vector<std::uint32_t> index(n * 3);
  for (size_t r = 0; r < n; ++r)
    for (int k = 0; k < 3; ++k) index[r * 3 + k] = std::uint32_t(records[r * 4 + k]);
  if (!buffer) glGenBuffers(1, &buffer);
  glBindVertexArray(vao);  // the element array binding is the vertex array's state
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(index.size() * sizeof(std::uint32_t)),
               index.empty() ? nullptr : index.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  return index.size() * sizeof(std::uint32_t);
}

// The curve's segments in order (K = 1, so segment s is record s), else the unique edges.
void Renderer::Impl::upload_edges() {
  if (edges_ready || !mesh) return;
  const Index ns = mesh->num_simplices();
  std::vector<std::int32_t> rec;
  if (K == 1) {
    rec.reserve(size_t(ns) * 4);
    for (Index s = 0; s < ns; ++s) {
      auto t = mesh->simplex(s);
      rec.insert(rec.end(), {std::int32_t(t[0]), std::int32_t(t[1]), 0, 0});
    }
  } else {
    std::vector<std::uint64_t> keys;
    keys.reserve(size_t(ns) * (K == 2 ? 3 : 6));
    for (Index s = 0; s < ns; ++s) {
      auto t = mesh->simplex(s);
      for (int i = 0; i <= K; ++i)
        for (int j = i + 1; j <= K; ++j) {
          std::uint64_t a = std::uint32_t(t[i]), b = std::uint32_t(t[j]);
          keys.push_back(a < b ? (a << 32 | b) : (b << 32 | a));
        }
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    rec.reserve(keys.size() * 4);
    for (auto k : keys)
      rec.insert(rec.end(), {std::int32_t(k >> 32), std::int32_t(k & 0xFFFFFFFFu), 0, 0});
  }
  edges.upload(rec);
  edge_count = GLsizei(rec.size() / 4);
  edges_ready = true;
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
  if (cpu_path) {
    // Rotated on the CPU each frame: U then V, one texel each.
    tangent_ambient = std::move(tan);
    tangent_tex.upload(std::vector<float>(size_t(nv) * 8, 0.0f));
  } else {
    // Layout per vertex: U blocks then V blocks (2·blocks texels).
    std::vector<float> data(size_t(nv) * blocks * 8, 0.0f);
    for (Index v = 0; v < nv; ++v)
      for (int k = 0; k < N; ++k) {
        data[size_t(v) * blocks * 8 + k] = float(tan[size_t(v) * 2 * N + k]);
        data[size_t(v) * blocks * 8 + blocks * 4 + k] = float(tan[size_t(v) * 2 * N + N + k]);
      }
    tangent_tex.upload(data);
  }
  tangents = true;
}

}  // namespace sw::render
