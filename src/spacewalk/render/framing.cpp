// Framing a picture: the 4D depth range of the colour map and the camera distance that fits
// the object into the image (renderer.hpp, depth_range, fit_distance, fit_view).
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/fit.hpp>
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
  if (!m.mesh) return v.distance;
  return render::fit_distance(*m.mesh, s.frame, v, radius_, aspect, margin);
}

void Renderer::fit_view(const SceneState& s, ViewOptions& v, const DrawOptions& d, int width,
                        int height) {
  width = std::max(width, 1), height = std::max(height, 1);
  v.shift_x = -double(color_bar_width(s, d, width, height)) / width;
  v.shift_y = -double(title_height(d, height)) / height;
  v.distance = fit_distance(s, v, double(width) / height);
}

}  // namespace sw::render
