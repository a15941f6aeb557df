// Which simplices a frame draws: the decimated index buffer of the interaction level of detail
// and the tetrahedra near the walker of a 3-manifold (renderer.hpp, DrawOptions::reduced and
// near_radius).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <algorithm>

namespace sw::render {

using detail::kTetFaces;

// Decimated triangles for interaction: every k-th simplex (all its triangles, so K = 3 keeps
// whole tetrahedra and per-simplex colours stay indexable: simplex = (primitive / div) · k),
// with k the smallest stride that meets the budget.
void Renderer::Impl::build_lod() {
  lod_count = 0;
  lod_stride = 1;
  if (!mesh || K < 2 || budget == 0) return;
  const size_t per_simplex = K == 3 ? 4 : 1;
  const size_t ns = size_t(mesh->num_simplices());
  const size_t total = ns * per_simplex;
  if (total <= budget) return;
  const size_t k = (total + budget - 1) / budget;
  const int tri_verts = int(per_simplex) * 3;
  std::vector<GLuint> idx;
  idx.reserve((ns / k + 1) * size_t(tri_verts));
  for (size_t s = 0; s < ns; s += k) {
    auto t = mesh->simplex(Index(s));
    if (K == 2) {
      for (int i = 0; i < 3; ++i) idx.push_back(GLuint(t[i]));
    } else {
      for (auto& fv : kTetFaces)
        for (int i : fv) idx.push_back(GLuint(t[i]));
    }
  }
  lod_count = detail::upload_indices(lod_ebo, idx, GL_STATIC_DRAW);
  lod_stride = int(k);
}

void Renderer::Impl::select_near(const ViewFrame& f, const Vec& center, double fade) {
  // View distance in the shader: |rows 0..3 of R (V − P)|; for a point x of a tet with centre c
  // and radius r it is >= |R4 (c − P)| − r, so a tet is drawn when that bound is below fade.
  const int rows = std::min(4, N);
  const Mat r4 = f.rotation.topRows(rows);
  const Vec p = f.origin - center;
  const Index nt = mesh->num_simplices();
  near_idx.clear();
  for (Index t = 0; t < nt; ++t) {
    const Eigen::Map<const Vec> c(&tet_center[size_t(t) * N], N);
    if ((r4 * (c - p)).norm() - tet_radius[size_t(t)] >= fade) continue;
    auto tv = mesh->simplex(t);
    for (auto& face : kTetFaces)
      for (int i : face) near_idx.push_back(GLuint(tv[i]));
  }
  near_count = detail::upload_indices(near_ebo, near_idx, GL_STREAM_DRAW);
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
  return size_t(reduced && m.lod_count ? m.lod_count : m.tri_count) / 3;
}

}  // namespace sw::render
