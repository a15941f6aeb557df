// Which simplices a frame draws: the decimated index buffer of the interaction level of detail
// and the tetrahedra near the walker of a 3-manifold (renderer.hpp, DrawOptions::reduced and
// near_radius).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace sw::render {

using detail::kTetFaces;

void detail::append_triangle_records(const SimplicialComplex& mesh, Index s,
                                     std::vector<std::int32_t>& out) {
  const auto t = mesh.simplex(s);
  if (mesh.simplex_dimension() == 2) {
    out.insert(out.end(),
               {std::int32_t(t[0]), std::int32_t(t[1]), std::int32_t(t[2]), std::int32_t(s)});
    return;
  }
  for (auto& fv : kTetFaces)
    out.insert(out.end(), {std::int32_t(t[fv[0]]), std::int32_t(t[fv[1]]), std::int32_t(t[fv[2]]),
                           std::int32_t(s)});
}

// Decimated triangles for interaction: every k-th simplex (all its triangles, so K = 3 keeps
// whole tetrahedra; each record carries its simplex, so per-simplex colours stay right), with
// k the smallest stride that meets the budget.
void Renderer::Impl::build_lod() {
  lod_count = 0;
  if (!mesh || K < 2 || budget == 0) return;
  const size_t per_simplex = K == 3 ? 4 : 1;
  const size_t ns = size_t(mesh->num_simplices());
  const size_t total = ns * per_simplex;
  if (total <= budget) return;
  const size_t k = (total + budget - 1) / budget;
  std::vector<std::int32_t> rec;
  rec.reserve((ns / k + 1) * per_simplex * 4);
  for (size_t s = 0; s < ns; s += k) detail::append_triangle_records(*mesh, Index(s), rec);
  lod_tris.upload(rec);
  lod_count = GLsizei(rec.size() / 4);
}

void Renderer::Impl::select_near(const ViewFrame& f, const Vec& center, double fade) {
  // View distance in the shader: |rows 0..3 of R (V − P)|; for a point x of a tet with centre c
  // and radius r it is >= |R4 (c − P)| − r, so a tet is drawn when that bound is below fade.
  const int rows = std::min(4, N);
  const Mat r4 = f.rotation.topRows(rows);
  const Vec p = f.origin - center;
  const Index nt = mesh->num_simplices();
  near_rec.clear();
  for (Index t = 0; t < nt; ++t) {
    const Eigen::Map<const Vec> c(&tet_center[size_t(t) * N], N);
    if ((r4 * (c - p)).norm() - tet_radius[size_t(t)] >= fade) continue;
    detail::append_triangle_records(*mesh, t, near_rec);
  }
  near_tris.upload(near_rec);
  near_count = GLsizei(near_rec.size() / 4);
}

void Renderer::set_triangle_budget(size_t triangles) {
  impl_->budget = triangles;
  impl_->build_lod();
}

size_t Renderer::triangle_budget() const {
  return impl_->budget;
}

size_t Renderer::drawn_triangles(bool reduced) const {
  const auto& m = *impl_;
  return size_t(reduced && m.lod_count ? m.lod_count : m.tri_count);
}

// The silhouette of a 3-manifold: where its 3D projection covers the screen. A camera ray
// that meets the projected volume enters it through the image of a boundary face or of a fold,
// a face whose two tetrahedra the projection turns to opposite orientations, so those faces
// alone cover what all the tetrahedra cover, at a cost of O(V + T) per frame instead of a fill
// of every tetrahedron's four faces.
void Renderer::Impl::select_outline(const ViewFrame& f, const Camera& cam) {
  outline_rec.clear();
  const Index nv = mesh->num_vertices(), nt = mesh->num_simplices();
  std::vector<Vec3> q(static_cast<size_t>(nv));
  for (Index i = 0; i < nv; ++i)
    q[size_t(i)] = project_to_volume(f, cam, mesh->position(i)).head<3>();
  std::vector<signed char> side(static_cast<size_t>(nt));
  for (Index t = 0; t < nt; ++t) {
    const auto v = mesh->simplex(t);
    const Vec3 a = q[size_t(v[0])];
    const double det = (q[size_t(v[1])] - a).cross(q[size_t(v[2])] - a).dot(q[size_t(v[3])] - a);
    side[size_t(t)] = det > 0 ? 1 : det < 0 ? -1 : 0;
  }
  for (Index t = 0; t < nt; ++t) {
    const auto v = mesh->simplex(t);
    for (int k = 0; k < 4; ++k) {
      const Index u = mesh->neighbor(t, k);
      if (u >= 0 && (u < t || (side[size_t(t)] == side[size_t(u)] && side[size_t(t)] != 0)))
        continue;  // shared with an earlier tetrahedron, or no fold there
      outline_rec.insert(
          outline_rec.end(),
          {std::int32_t(v[size_t(kTetFaces[k][0])]), std::int32_t(v[size_t(kTetFaces[k][1])]),
           std::int32_t(v[size_t(kTetFaces[k][2])]), std::int32_t(t)});
    }
  }
  outline_tris.upload(outline_rec);
  outline_count = GLsizei(outline_rec.size() / 4);
}

}  // namespace sw::render
