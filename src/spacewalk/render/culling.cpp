// Which chunks of the surface a view draws, and how finely (renderer.hpp, DrawOptions::cull
// and detail_px): a bounding sphere per run of triangle records and per group of runs,
// carried through the same chain as the vertex shader (view.hpp), tested against the planes
// of the view volume, and the group's coarse versions' displacement projected to pixels.
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sw::render {
namespace {

// The bits of x spread to every `stride`-th bit, from bit 0.
std::uint64_t spread_bits(std::uint32_t x, int bits, int stride) {
  std::uint64_t out = 0;
  for (int b = 0; b < bits; ++b) out |= std::uint64_t((x >> b) & 1u) << (b * stride);
  return out;
}

}  // namespace

std::vector<Index> detail::spatial_order(const SimplicialComplex& mesh, const Vec& center,
                                         double radius) {
  const int N = mesh.ambient_dimension(), K = mesh.simplex_dimension();
  const int dims = std::min(4, N), bits = dims == 4 ? 8 : 10;  // 32 or 30 bits of cell code
  const double cells = double(1u << bits);
  const Index ns = mesh.num_simplices();
  std::vector<std::uint64_t> keys(static_cast<size_t>(ns));
  const double scale = radius > 0 ? cells / (2.0 * radius) : 0.0;
  for (Index s = 0; s < ns; ++s) {
    const auto t = mesh.simplex(s);
    std::uint64_t code = 0;
    for (int k = 0; k < dims; ++k) {
      double c = 0;
      for (int i = 0; i <= K; ++i) c += mesh.position(t[i])[k];
      c = c / (K + 1) - center[k] + radius;
      const double q = std::clamp(std::isfinite(c) ? c * scale : 0.0, 0.0, cells - 1.0);
      code |= spread_bits(std::uint32_t(q), bits, dims) << k;
    }
    keys[size_t(s)] = code << 32 | std::uint64_t(std::uint32_t(s));
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Index> order(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) order[i] = Index(keys[i] & 0xFFFFFFFFu);
  return order;
}

void Renderer::Impl::build_chunks(const std::vector<std::int32_t>& records, const Vec& center,
                                  double scale) {
  chunk_center.clear();
  chunk_radius.clear();
  if (!mesh) return;
  const size_t nrec = records.size() / 4;
  const size_t nchunks = (nrec + kChunkRecords - 1) / kChunkRecords;
  chunk_center.assign(nchunks * size_t(N), 0.0);
  chunk_radius.assign(nchunks, 0.0);
  const double* pos = mesh->positions().data();
  Vec lo(N), hi(N);
  for (size_t c = 0; c < nchunks; ++c) {
    const size_t r0 = c * kChunkRecords, r1 = std::min(nrec, r0 + kChunkRecords);
    lo.setConstant(1e300), hi.setConstant(-1e300);
    for (size_t r = r0; r < r1; ++r)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Map<const Vec> p(pos + size_t(records[r * 4 + k]) * N, N);
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      }
    const Vec mid = 0.5 * (lo + hi);
    double rr = 0;
    for (size_t r = r0; r < r1; ++r)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Map<const Vec> p(pos + size_t(records[r * 4 + k]) * N, N);
        rr = std::max(rr, (p - mid).squaredNorm());
      }
    const Vec rel = mid - center;
    std::copy(rel.data(), rel.data() + N, &chunk_center[c * N]);
    // Vertices and the view reach the shader as floats: a margin for their rounding.
    chunk_radius[c] = std::sqrt(rr) * (1.0 + 1e-5) + 1e-5 * (rel.norm() + scale);
  }
}

namespace {

// The view volume of a frame and camera, and balls of R^N carried into it.
struct ViewVolume {
  Mat r4;
  Vec p;
  Eigen::Matrix<double, 6, 4> planes;
  double eye = 1;
  bool persp4 = false;

  ViewVolume(const ViewFrame& f, const Camera& cam, const Vec& center, int N)
      : r4(f.rotation.topRows(std::min(4, N))),
        p(f.origin - center),
        eye(cam.eye4),
        persp4(cam.perspective4 && N >= 4) {
    // The planes in projection-volume coordinates q (Gribb & Hartmann): row 3 ± rows 0, 1, 2
    // of proj · view, each scaled to a unit normal so a plane value is a distance.
    const Mat4 m = cam.proj * cam.view;
    for (int i = 0; i < 3; ++i) {
      planes.row(2 * i) = m.row(3) + m.row(i);
      planes.row(2 * i + 1) = m.row(3) - m.row(i);
    }
    for (int i = 0; i < 6; ++i) {
      const double n = planes.row(i).head<3>().norm();
      if (n > 0) planes.row(i) /= n;
    }
  }

  // The image of the ball |x − c| <= r (c relative to the mesh centre) in projection-volume
  // coordinates: inside the ball (q, rq); `scale` bounds how much the 4D perspective
  // stretches a displacement there. False where the ball reaches the 4D eye (the shader
  // clamps the scale there, so nothing is bounded).
  bool project(const double* c, double r, Vec3& q, double& rq, double& scale) const {
    const Eigen::Map<const Vec> cc(c, p.size());
    Vec4 v = Vec4::Zero();
    v.head(r4.rows()) = r4 * (cc - p);
    q = v.head<3>();
    rq = r;
    scale = 1;
    if (!persp4) return true;
    // Step 2 of view.hpp on the ball: w lies in [w_c − r, w_c + r], so the perspective scale
    // e / (e + w) lies in [s0, s1] and the image lies in the ball around q_c (s0 + s1) / 2 of
    // radius |q_c| (s1 − s0) / 2 + r s1.
    const double d0 = eye + v[3] - r, d1 = eye + v[3] + r;
    if (d0 <= kMinEyeDenominator * eye) return false;
    const double s0 = eye / d1, s1 = eye / d0;
    rq = q.norm() * 0.5 * (s1 - s0) + r * s1;
    // d(v_xyz s) = s dv_xyz − v_xyz s / (e + w) dw
    scale = s1 * (1.0 + (q.norm() + r) / d0);
    q *= 0.5 * (s0 + s1);
    return true;
  }

  bool inside(const Vec3& q, double rq) const {
    for (int i = 0; i < 6; ++i)
      if (planes.row(i).head<3>().dot(q) + planes(i, 3) < -rq) return false;
    return true;
  }
};

void add_range(std::vector<std::pair<GLsizei, GLsizei>>& out, GLsizei first, GLsizei count) {
  if (count <= 0) return;
  if (!out.empty() && out.back().first + out.back().second == first)
    out.back().second += count;
  else
    out.emplace_back(first, count);
}

}  // namespace

Renderer::Impl::SurfaceRanges Renderer::Impl::surface_ranges(const ViewFrame& f, const Camera& cam,
                                                             const Vec& center, const Viewport& vp,
                                                             double detail_px, bool cull) const {
  SurfaceRanges out;
  const size_t nchunks = chunk_radius.size();
  if (nchunks == 0 || (!cull && (detail_px <= 0 || coarse.empty()))) {
    add_range(out.fine, 0, tri_count);
    return out;
  }
  const ViewVolume vol(f, cam, center, N);
  // Pixels per unit of eye-space displacement at clip w = 1 (the larger image axis).
  const double px =
      std::max(std::abs(cam.proj(0, 0)) * vp.width, std::abs(cam.proj(1, 1)) * vp.height) / 2;
  auto chunks = [&](size_t c0, size_t c1) {
    for (size_t c = c0; c < c1; ++c) {
      Vec3 q;
      double rq = 0, scale = 1;
      if (cull && vol.project(&chunk_center[c * N], chunk_radius[c], q, rq, scale) &&
          !vol.inside(q, rq))
        continue;
      const GLsizei first = GLsizei(c) * kChunkRecords;
      add_range(out.fine, first, std::min<GLsizei>(kChunkRecords, tri_count - first));
    }
  };
  const bool detail = detail_px > 0 && !coarse.empty();
  const size_t ngroups = detail ? group_radius.size() : 0;
  for (size_t g = 0; g < ngroups; ++g) {
    const size_t c0 = g * kGroupChunks, c1 = std::min(nchunks, c0 + kGroupChunks);
    Vec3 q;
    double rq = 0, scale = 1;
    if (!vol.project(&group_center[g * N], group_radius[g], q, rq, scale)) {
      chunks(c0, c1);
      continue;
    }
    if (cull && !vol.inside(q, rq)) continue;
    // A displacement d of a vertex in the ball moves its image by at most
    // d · scale · px (1 + ρ / w) / w pixels, w the least clip w of the ball, ρ its greatest
    // distance from the eye's axis: d(x / w) = dx / w − x dw / w².
    const Vec4 e = cam.view * Vec4(q[0], q[1], q[2], 1.0);
    const double w = -e[2] - rq, rho = e.head<2>().norm() + rq;
    int level = -1;
    if (w > 1e-9 * (std::abs(e[2]) + rq))
      for (int l = kDetailLevels - 1; l >= 0 && level < 0; --l) {
        const CoarseRange& cr = coarse[g * kDetailLevels + size_t(l)];
        const double to_px = scale * px * (1.0 + rho / w) / w;
        if (cr.off * to_px <= detail_px && cr.error * to_px <= kSlide * detail_px) level = l;
      }
    if (level < 0) {
      chunks(c0, c1);
      continue;
    }
    const CoarseRange& cr = coarse[g * kDetailLevels + size_t(level)];
    add_range(out.coarse, cr.first, cr.count);
  }
  if (!detail) chunks(0, nchunks);
  return out;
}

size_t Renderer::last_drawn_triangles() const {
  return impl_->last_drawn;
}

}  // namespace sw::render
