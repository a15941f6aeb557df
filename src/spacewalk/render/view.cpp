#include <spacewalk/render/view.hpp>

#include <algorithm>
#include <cmath>

namespace sw::render {

Camera make_camera(const ViewOptions& v, double radius, double aspect) {
  Camera c;
  radius = radius > 0 ? radius : 1.0;
  c.perspective4 = v.projection == Projection4D::kPerspective;
  c.eye4 = std::max(v.eye4d, 0.05) * radius;
  // Projection volume (x, y, z=gaze) → GL world: screen mode keeps x right, y up and the
  // gaze going into the screen (GL −z); treadmill maps the x–y plane to the floor (GL x–z),
  // +y forward (into the screen), the gaze z pointing down like gravity.
  Mat4 orient = Mat4::Identity();
  if (v.orientation == Orientation::kScreen) {
    orient(2, 2) = -1;
  } else {
    orient << 1, 0, 0, 0,  //
        0, 0, -1, 0,       //
        0, -1, 0, 0,       //
        0, 0, 0, 1;
    const double p = v.treadmill_pitch_deg * M_PI / 180.0;
    Mat4 pitch = Mat4::Identity();
    pitch(1, 1) = std::cos(p), pitch(1, 2) = -std::sin(p);
    pitch(2, 1) = std::sin(p), pitch(2, 2) = std::cos(p);
    orient = pitch * orient;
  }
  Mat4 turn = Mat4::Identity();
  turn.topLeftCorner<3, 3>() = v.turn;
  Mat4 back = Mat4::Identity();
  const double dist = std::max(v.distance, 0.01) * radius;
  back(2, 3) = -dist;
  c.view = back * orient * turn;
  const double n = std::max(dist - 4.0 * radius, dist * 0.01), f = dist + 6.0 * radius;
  const double t = std::tan(std::clamp(v.fov_deg, 1.0, 170.0) * M_PI / 360.0);
  c.proj = Mat4::Zero();
  c.proj(0, 0) = 1.0 / (t * std::max(aspect, 1e-6));
  c.proj(1, 1) = 1.0 / t;
  c.proj(2, 2) = -(f + n) / (f - n);
  c.proj(2, 3) = -2.0 * f * n / (f - n);
  c.proj(3, 2) = -1.0;
  return c;
}

Vec4 project_to_volume(const ViewFrame& f, const Camera& cam, const Eigen::Ref<const Vec>& p) {
  const int N = f.dimension();
  const int rows = std::min(N, 4);
  Vec4 v = Vec4::Zero();
  v.head(rows) = f.rotation.topRows(rows) * (p - f.origin);
  double s = 1.0;
  if (cam.perspective4) s = cam.eye4 / std::max(cam.eye4 + v[3], kMinEyeDenominator * cam.eye4);
  return {v[0] * s, v[1] * s, v[2] * s, v[3]};
}

bool project_to_ndc(const ViewFrame& f, const Camera& cam, const Eigen::Ref<const Vec>& p,
                    Vec3& ndc) {
  Vec4 q = project_to_volume(f, cam, p);
  Vec4 clip = cam.proj * cam.view * Vec4(q[0], q[1], q[2], 1.0);
  if (clip[3] <= 0) return false;
  ndc = clip.head<3>() / clip[3];
  return true;
}

Mat3 rolling_ball(double dx, double dy, double ball_px) {
  const double d = std::hypot(dx, dy);
  if (d <= 0 || ball_px <= 0) return Mat3::Identity();
  // Axis perpendicular to the drag in the screen plane; the volume's z is the gaze (into the
  // screen), so this sign makes the side facing the viewer follow the drag (dy > 0 is up).
  Vec3 axis(dy / d, -dx / d, 0.0);
  return Eigen::AngleAxisd(d / ball_px, axis).toRotationMatrix();
}

}  // namespace sw::render
