// Framing a picture: the 4D depth range of the colour map and the camera distance that fits
// the object into the image (renderer.hpp, depth_range, fit_distance, fit_view).
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <algorithm>
#include <cmath>

namespace sw::render {

std::pair<double, double> Renderer::depth_range(const ViewFrame& f, const DrawOptions& d) const {
  if (d.depth_lo < d.depth_hi) return {d.depth_lo, d.depth_hi};
  const auto& m = *impl_;
  const int n = f.dimension();
  if (n < 4 || !m.mesh || m.N != n) return {-radius_, radius_};
  // w = row_3 · (V − P): the range of row_3 · V over the drawn points, shifted once.
  const Eigen::RowVectorXd w = f.rotation.row(3);
  double lo = 1e300, hi = -1e300;
  const double* pos = m.mesh->positions().data();
  const Index nv = m.mesh->num_vertices();
  for (Index i = 0; i < nv; ++i) {
    const double x = w * Eigen::Map<const Vec>(pos + size_t(i) * n, n);
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (d.paths && m.paths.N == n)
    for (size_t i = 0; i < m.paths.npts; ++i) {
      const double x = w * Eigen::Map<const Vec>(&m.paths.ambient[i * n], n);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
  if (lo > hi) return {-radius_, radius_};
  const double shift = w * f.origin;
  lo -= shift, hi -= shift;
  // A flat w (a surface lying in a hyperplane) still needs a non-empty range.
  const double pad = std::max(1e-9 * radius_, 0.0);
  if (hi - lo < 2 * pad) lo -= pad, hi += pad;
  return {lo, hi};
}

double Renderer::fit_distance(const SceneState& s, const ViewOptions& v, double aspect,
                              double margin) const {
  const auto& m = *impl_;
  const Camera cam = make_camera(v, radius_, aspect);
  const double t = std::tan(std::clamp(v.fov_deg, 1.0, 170.0) * M_PI / 360.0);
  const double k = 1.0 - std::clamp(margin, 0.0, 0.9);
  // The view centre moved by shift leaves 1 − |shift| of the half-image on its short side.
  const double ty = t * k * (1 - std::min(std::abs(v.shift_y), 0.9)),
               tx = t * std::max(aspect, 1e-6) * k * (1 - std::min(std::abs(v.shift_x), 0.9));
  const double dist = std::max(v.distance, 0.01) * radius_;
  // In eye coordinates a point (x, y, z) is inside the frustum at camera distance D' = D + δ
  // when |x| <= tx (δ − z) and |y| <= ty (δ − z) (the camera looks down −z).
  double need = -1e300;
  if (m.mesh && s.frame.dimension() == m.N)
    for (Index i = 0; i < m.mesh->num_vertices(); ++i) {
      const Vec4 q = project_to_volume(s.frame, cam, m.mesh->position(i));
      const Vec4 e = cam.view * Vec4(q[0], q[1], q[2], 1.0);
      need = std::max(need, e[2] + std::max(std::abs(e[0]) / tx, std::abs(e[1]) / ty));
    }
  if (need < -1e299) return v.distance;
  return std::max(dist + need, 0.05 * radius_) / radius_;
}

void Renderer::fit_view(const SceneState& s, ViewOptions& v, const DrawOptions& d, int width,
                        int height) {
  width = std::max(width, 1), height = std::max(height, 1);
  v.shift_x = -double(color_bar_width(s, d, width, height)) / width;
  v.shift_y = -double(title_height(d, height)) / height;
  v.distance = fit_distance(s, v, double(width) / height);
}

}  // namespace sw::render
