// Which chunks of the surface a view can show (renderer.hpp, DrawOptions::cull): a bounding
// sphere per run of triangle records, carried through the same chain as the vertex shader
// (view.hpp) and tested against the planes of the view volume.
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

std::vector<std::pair<GLsizei, GLsizei>> Renderer::Impl::visible_ranges(const ViewFrame& f,
                                                                        const Camera& cam,
                                                                        const Vec& center) const {
  std::vector<std::pair<GLsizei, GLsizei>> out;
  const size_t nchunks = chunk_radius.size();
  const int rows = std::min(4, N);
  const Mat r4 = f.rotation.topRows(rows);
  const Vec p = f.origin - center;
  // The planes of the view volume in projection-volume coordinates q (Gribb & Hartmann): row 3
  // ± rows 0, 1, 2 of proj · view, each scaled to a unit normal so a plane value is a distance.
  const Mat4 m = cam.proj * cam.view;
  Eigen::Matrix<double, 6, 4> planes;
  for (int i = 0; i < 3; ++i) {
    planes.row(2 * i) = m.row(3) + m.row(i);
    planes.row(2 * i + 1) = m.row(3) - m.row(i);
  }
  for (int i = 0; i < 6; ++i) {
    const double n = planes.row(i).head<3>().norm();
    if (n > 0) planes.row(i) /= n;
  }
  const double eye = cam.eye4;
  for (size_t c = 0; c < nchunks; ++c) {
    const Eigen::Map<const Vec> cc(&chunk_center[c * N], N);
    const double r = chunk_radius[c];
    Vec4 v = Vec4::Zero();
    v.head(rows) = r4 * (cc - p);
    // Step 2 of view.hpp on the ball |v − v_c| <= r: w lies in [w_c − r, w_c + r], so the
    // perspective scale e / (e + w) lies in [s0, s1] and the image of the ball lies in the
    // ball around q_c (s0 + s1) / 2 of radius |q_c| (s1 − s0) / 2 + r s1.
    Vec3 q = v.head<3>();
    double rq = r;
    bool keep = false;
    if (cam.perspective4 && N >= 4) {
      const double d0 = eye + v[3] - r, d1 = eye + v[3] + r;
      if (d0 <= kMinEyeDenominator * eye) {
        keep = true;  // reaches the 4D eye, where the shader clamps the scale
      } else {
        const double s0 = eye / d1, s1 = eye / d0;
        rq = q.norm() * 0.5 * (s1 - s0) + r * s1;
        q *= 0.5 * (s0 + s1);
      }
    }
    if (!keep) {
      keep = true;
      for (int i = 0; i < 6 && keep; ++i)
        keep = planes.row(i).head<3>().dot(q) + planes(i, 3) >= -rq;
    }
    if (!keep) continue;
    const GLsizei first = GLsizei(c) * kChunkRecords;
    const GLsizei count = std::min<GLsizei>(kChunkRecords, tri_count - first);
    if (!out.empty() && out.back().first + out.back().second == first)
      out.back().second += count;
    else
      out.emplace_back(first, count);
  }
  return out;
}

size_t Renderer::last_drawn_triangles() const {
  return impl_->last_drawn;
}

}  // namespace sw::render
