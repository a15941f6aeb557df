// Which simplices a frame draws: the decimated index buffer of the interaction level of detail
// and the tetrahedra near the walker of a 3-manifold (renderer.hpp, DrawOptions::reduced and
// near_radius).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <algorithm>
#include <cstdint>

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

}  // namespace sw::render
