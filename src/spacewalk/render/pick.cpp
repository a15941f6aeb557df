// Picking the simplex under a pixel by casting on the CPU through the drawing's projection
// (renderer.hpp, pick).
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <cmath>

namespace sw::render {

bool Renderer::pick(const SceneState& s, const ViewOptions& v, const Viewport& vp, double px,
                    double py, Index& face, Vec& bary) const {
  const auto& m = *impl_;
  if (!m.mesh || m.K != 2 || s.frame.dimension() != m.N) return false;
  const Camera cam = make_camera(v, radius_, double(vp.width) / std::max(vp.height, 1));
  const double x = px / vp.width * 2 - 1, y = 1 - py / vp.height * 2;
  const Mat4 pv = cam.proj * cam.view;
  double best = 2.0;
  face = -1;
  const auto& c = *m.mesh;
  for (Index t = 0; t < c.num_simplices(); ++t) {
    auto tv = c.simplex(t);
    Vec2 sp[3];
    double cw[3], cz[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      Vec4 q = project_to_volume(s.frame, cam, c.position(tv[k]));
      Vec4 clip = pv * Vec4(q[0], q[1], q[2], 1.0);
      if (clip[3] <= 0) ok = false;
      sp[k] = clip.head<2>() / clip[3];
      cw[k] = clip[3];
      cz[k] = clip[2] / clip[3];
    }
    if (!ok) continue;
    const double det =
        (sp[1] - sp[0]).x() * (sp[2] - sp[0]).y() - (sp[1] - sp[0]).y() * (sp[2] - sp[0]).x();
    if (std::abs(det) < 1e-300) continue;
    const Vec2 d(x - sp[0].x(), y - sp[0].y());
    const double b1 = (d.x() * (sp[2] - sp[0]).y() - d.y() * (sp[2] - sp[0]).x()) / det;
    const double b2 = ((sp[1] - sp[0]).x() * d.y() - (sp[1] - sp[0]).y() * d.x()) / det;
    const double b0 = 1 - b1 - b2;
    if (b0 < 0 || b1 < 0 || b2 < 0) continue;
    const double z = b0 * cz[0] + b1 * cz[1] + b2 * cz[2];
    if (z < best) {
      best = z;
      face = t;
      // Screen barycentrics → the triangle's own (perspective-correct: divide by clip w).
      Vec3 pc(b0 / cw[0], b1 / cw[1], b2 / cw[2]);
      bary = pc / pc.sum();
    }
  }
  return face >= 0;
}

}  // namespace sw::render
