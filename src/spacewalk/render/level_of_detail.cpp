// Which simplices a frame draws: the decimated index buffer of the interaction level of detail,
// the coarse versions of the far surface and the tetrahedra near the walker of a 3-manifold
// (renderer.hpp, DrawOptions::reduced, detail_px and near_radius).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <algorithm>
#include <array>
#include <cmath>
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

// Vertex clustering (Rossignac & Borrel 1993) per group of chunks: the group's vertices fall
// into cells of a grid of side h in their first four coordinates; each cell's vertices move
// to the one nearest the cell's mean, or to a vertex of the cell that stays (shared with
// another group or on the mesh's boundary), and the triangles that keep three distinct
// corners are the coarse version. Each record keeps its simplex, so per-simplex colours hold.
// On a smooth surface a vertex mostly slides along it: the version keeps how far a vertex
// moved and how far it left the planes of its triangles, which is what moves a silhouette.
void Renderer::Impl::build_coarse(const std::vector<std::int32_t>& records) {
  coarse.clear();
  group_center.clear();
  group_radius.clear();
  std::vector<std::int32_t> out;
  const size_t nchunks = chunk_radius.size();
  if (K == 2 && nchunks > size_t(kGroupChunks)) {
    const size_t nrec = records.size() / 4, nv = size_t(mesh->num_vertices());
    const size_t group_records = size_t(kGroupChunks) * kChunkRecords;
    const size_t ngroups = (nrec + group_records - 1) / group_records;
    const int dims = std::min(4, N);
    const double* pos = mesh->positions().data();
    auto at = [&](std::int32_t v) { return pos + size_t(v) * N; };
    auto dist2 = [&](const double* x, const double* y) {
      double d = 0;
      for (int k = 0; k < N; ++k) d += (x[k] - y[k]) * (x[k] - y[k]);
      return d;
    };
    // The vertices that stay at every level.
    std::vector<std::int32_t> owner(nv, -1);
    std::vector<std::uint8_t> stays(nv, 0);
    for (size_t r = 0; r < nrec; ++r) {
      const std::int32_t g = std::int32_t(r / group_records);
      const auto s = Index(records[r * 4 + 3]);
      for (int k = 0; k < 3; ++k) {
        const std::int32_t v = records[r * 4 + k];
        if (owner[size_t(v)] < 0)
          owner[size_t(v)] = g;
        else if (owner[size_t(v)] != g)
          stays[size_t(v)] = 1;
        if (mesh->neighbor(s, k) < 0) {  // the facet opposite local vertex k: the boundary
          stays[size_t(records[r * 4 + (k + 1) % 3])] = 1;
          stays[size_t(records[r * 4 + (k + 2) % 3])] = 1;
        }
      }
    }
    std::vector<std::int32_t> rep(nv), seen(nv, -1), verts;
    struct Cell {
      std::uint64_t key;
      std::int32_t v;
    };
    std::vector<Cell> cells;
    const size_t n = static_cast<size_t>(N);
    std::vector<double> mean(n), u1(n), u2(n);
    std::vector<std::array<std::int32_t, 4>> tris;  // sorted corners, then the record
    group_center.assign(ngroups * size_t(N), 0.0);
    group_radius.assign(ngroups, 0.0);
    for (size_t g = 0; g < ngroups; ++g) {
      const size_t r0 = g * group_records, r1 = std::min(nrec, r0 + group_records);
      // Its ball: around the mean of its chunks' centres, holding each chunk's ball.
      const size_t c0 = g * kGroupChunks, c1 = std::min(nchunks, c0 + kGroupChunks);
      double* gc = &group_center[g * N];
      for (size_t c = c0; c < c1; ++c)
        for (int k = 0; k < N; ++k) gc[k] += chunk_center[c * N + k] / double(c1 - c0);
      for (size_t c = c0; c < c1; ++c)
        group_radius[g] =
            std::max(group_radius[g], std::sqrt(dist2(&chunk_center[c * N], gc)) + chunk_radius[c]);
      verts.clear();
      double edge = 0, lo[4] = {1e300, 1e300, 1e300, 1e300};
      for (size_t r = r0; r < r1; ++r)
        for (int k = 0; k < 3; ++k) {
          const std::int32_t v = records[r * 4 + k];
          edge += std::sqrt(dist2(at(v), at(records[r * 4 + (k + 1) % 3])));
          if (seen[size_t(v)] == std::int32_t(g)) continue;
          seen[size_t(v)] = std::int32_t(g);
          verts.push_back(v);
          for (int d = 0; d < dims; ++d) lo[d] = std::min(lo[d], at(v)[d]);
        }
      edge /= double(3 * (r1 - r0));
      for (int l = 0; l < kDetailLevels; ++l) {
        const double h = edge * double(2 << l);
        CoarseRange cr;
        cr.first = GLsizei(out.size() / 4);
        if (!(h > 0) || !std::isfinite(h)) {
          cr.error = cr.off = HUGE_VAL;  // never drawn instead of the group
          coarse.push_back(cr);
          continue;
        }
        cells.clear();
        for (const std::int32_t v : verts) {
          std::uint64_t key = 0;
          for (int k = 0; k < dims; ++k)
            key =
                key << 16 | std::min<std::uint64_t>(0xFFFF, std::uint64_t((at(v)[k] - lo[k]) / h));
          cells.push_back({key, v});
        }
        std::sort(cells.begin(), cells.end(), [](const Cell& x, const Cell& y) {
          return x.key != y.key ? x.key < y.key : x.v < y.v;
        });
        for (size_t i = 0; i < cells.size();) {
          size_t j = i;
          std::fill(mean.begin(), mean.end(), 0.0);
          std::int32_t keep = -1;
          for (; j < cells.size() && cells[j].key == cells[i].key; ++j) {
            for (int k = 0; k < N; ++k) mean[size_t(k)] += at(cells[j].v)[k];
            if (keep < 0 && stays[size_t(cells[j].v)]) keep = cells[j].v;
          }
          for (double& m : mean) m /= double(j - i);
          if (keep < 0) {
            double best = 1e300;
            for (size_t k = i; k < j; ++k) {
              const double d = dist2(at(cells[k].v), mean.data());
              if (d < best) best = d, keep = cells[k].v;
            }
          }
          for (size_t k = i; k < j; ++k) {
            const std::int32_t v = cells[k].v;
            rep[size_t(v)] = stays[size_t(v)] ? v : keep;
            cr.error = std::max(cr.error, dist2(at(v), at(rep[size_t(v)])));
          }
          i = j;
        }
        cr.error = std::sqrt(cr.error);
        // How far a moved vertex leaves the surface: its distance in R^N from the plane of
        // each triangle it was a corner of.
        for (size_t r = r0; r < r1; ++r) {
          const std::int32_t* t = &records[r * 4];
          if (rep[size_t(t[0])] == t[0] && rep[size_t(t[1])] == t[1] && rep[size_t(t[2])] == t[2])
            continue;  // nothing of it moved
          const double* a = at(t[0]);
          double n1 = 0, n12 = 0, n2 = 0;
          for (int k = 0; k < N; ++k) {
            u1[size_t(k)] = at(t[1])[k] - a[k], u2[size_t(k)] = at(t[2])[k] - a[k];
            n1 += u1[size_t(k)] * u1[size_t(k)];
          }
          if (!(n1 > 0)) continue;
          n1 = std::sqrt(n1);
          for (int k = 0; k < N; ++k) u1[size_t(k)] /= n1, n12 += u2[size_t(k)] * u1[size_t(k)];
          for (int k = 0; k < N; ++k)
            u2[size_t(k)] -= n12 * u1[size_t(k)], n2 += u2[size_t(k)] * u2[size_t(k)];
          n2 = std::sqrt(n2);
          if (!(n2 > 1e-12 * n1)) continue;
          for (double& x : u2) x /= n2;
          for (int c = 0; c < 3; ++c) {
            const double* x = at(rep[size_t(t[c])]);
            double dd = 0, t1 = 0, t2 = 0;
            for (int k = 0; k < N; ++k) {
              const double d = x[k] - a[k];
              dd += d * d, t1 += d * u1[size_t(k)], t2 += d * u2[size_t(k)];
            }
            cr.off = std::max(cr.off, std::sqrt(std::max(0.0, dd - t1 * t1 - t2 * t2)));
          }
        }
        tris.clear();
        for (size_t r = r0; r < r1; ++r) {
          std::array<std::int32_t, 4> t{rep[size_t(records[r * 4])],
                                        rep[size_t(records[r * 4 + 1])],
                                        rep[size_t(records[r * 4 + 2])], std::int32_t(r)};
          if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
          std::sort(t.begin(), t.begin() + 3);
          tris.push_back(t);
        }
        // One triangle per corner set (the clusters fold some onto each other), in record order.
        std::sort(tris.begin(), tris.end());
        tris.erase(std::unique(tris.begin(), tris.end(),
                               [](const auto& x, const auto& y) {
                                 return x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
                               }),
                   tris.end());
        std::sort(tris.begin(), tris.end(),
                  [](const auto& x, const auto& y) { return x[3] < y[3]; });
        for (const auto& t : tris) {
          const size_t r = size_t(t[3]);
          out.insert(out.end(), {rep[size_t(records[r * 4])], rep[size_t(records[r * 4 + 1])],
                                 rep[size_t(records[r * 4 + 2])], records[r * 4 + 3]});
        }
        cr.count = GLsizei(out.size() / 4) - cr.first;
        coarse.push_back(cr);
      }
    }
  }
  coarse_tris.upload(out);
  index_bytes += upload_index(coarse_index, out);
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
