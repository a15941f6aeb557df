// Camera distances that frame a whole object (fit.hpp).
#include <spacewalk/render/fit.hpp>

#include <algorithm>
#include <cmath>

namespace sw::render {

double fit_distance(const SimplicialComplex& mesh, const ViewFrame& f, const ViewOptions& v,
                    double radius, double aspect, double margin) {
  if (f.dimension() != mesh.ambient_dimension() || mesh.num_vertices() == 0) return v.distance;
  radius = radius > 0 ? radius : 1.0;
  const Camera cam = make_camera(v, radius, aspect);
  const double t = std::tan(std::clamp(v.fov_deg, 1.0, 170.0) * M_PI / 360.0);
  const double k = 1.0 - std::clamp(margin, 0.0, 0.9);
  // The view centre moved by shift leaves 1 − |shift| of the half-image on its short side.
  const double ty = t * k * (1 - std::min(std::abs(v.shift_y), 0.9)),
               tx = t * std::max(aspect, 1e-6) * k * (1 - std::min(std::abs(v.shift_x), 0.9));
  const double dist = std::max(v.distance, 0.01) * radius;
  // In eye coordinates a point (x, y, z) is inside the frustum at camera distance D' = D + δ
  // when |x| <= tx (δ − z) and |y| <= ty (δ − z) (the camera looks down −z).
  double need = -1e300;
  for (Index i = 0; i < mesh.num_vertices(); ++i) {
    const Vec4 q = project_to_volume(f, cam, mesh.position(i));
    const Vec4 e = cam.view * Vec4(q[0], q[1], q[2], 1.0);
    need = std::max(need, e[2] + std::max(std::abs(e[0]) / tx, std::abs(e[1]) / ty));
  }
  return std::max(dist + need, 0.05 * radius) / radius;
}

double fit_distance_any_turn(const SimplicialComplex& mesh, const ViewFrame& f,
                             const ViewOptions& v, double radius, double aspect, double margin) {
  if (f.dimension() != mesh.ambient_dimension() || mesh.num_vertices() == 0) return v.distance;
  radius = radius > 0 ? radius : 1.0;
  const Camera cam = make_camera(v, radius, aspect);
  // The turn and the camera rotate about the projection volume's origin (the frame's P).
  double r = 0;
  for (Index i = 0; i < mesh.num_vertices(); ++i)
    r = std::max(r, project_to_volume(f, cam, mesh.position(i)).head<3>().norm());
  const double half = std::clamp(v.fov_deg, 1.0, 170.0) * M_PI / 360.0;
  const double half_short = aspect >= 1 ? half : std::atan(std::tan(half) * aspect);
  const double k = 1.0 - std::clamp(margin, 0.0, 0.9);
  return std::max(r / std::sin(half_short * k), 0.05 * radius) / radius;
}

}  // namespace sw::render
