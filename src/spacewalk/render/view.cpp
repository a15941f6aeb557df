#include <spacewalk/render/view.hpp>

#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/number_text.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace sw::render {

Mat3 orientation_matrix(Orientation o) {
  // Screen keeps x right, y up and the gaze going into the screen (GL −z); treadmill maps the
  // x–y plane to the floor (GL x–z), +y forward (into the screen), the gaze z pointing down.
  Mat3 m;
  if (o == Orientation::kScreen)
    m << 1, 0, 0, 0, 1, 0, 0, 0, -1;
  else
    m << 1, 0, 0, 0, 0, -1, 0, -1, 0;
  return m;
}

Mat3 device_to_view(Orientation o) {
  // Device axes in the GL world are (x, y, −z); the inverse of the orientation brings them
  // into the volume. Both factors are reflections, so the product is a rotation.
  return orientation_matrix(o).transpose() * orientation_matrix(Orientation::kScreen);
}

Camera make_camera(const ViewOptions& v, double radius, double aspect) {
  Camera c;
  radius = radius > 0 ? radius : 1.0;
  c.perspective4 = v.projection == Projection4D::kPerspective;
  c.eye4 = std::max(v.eye4d, 0.05) * radius;
  Mat4 orient = Mat4::Identity();
  orient.topLeftCorner<3, 3>() = orientation_matrix(v.orientation);
  if (v.orientation == Orientation::kTreadmill) {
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
  c.proj(0, 2) = -v.shift_x;  // x_ndc += shift_x (clip w = −z_eye)
  c.proj(1, 2) = -v.shift_y;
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

namespace {

std::vector<std::string> split_items(const std::string& spec) {
  std::vector<std::string> out;
  std::stringstream ss(spec);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

double parse_degrees(const std::string& item, const std::string& text, const char* what) {
  double a = 0;
  if (!parse_double(text, a) || !std::isfinite(a))
    throw ArgumentError(
        fmt::format("{} '{}': the angle '{}' is not a number of degrees", what, item, text));
  return a * M_PI / 180.0;
}

}  // namespace

void apply_rotate4(Mat& r, const std::string& spec) {
  const int n = int(r.rows());
  for (const std::string& item : split_items(spec)) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      throw ArgumentError(fmt::format(
          "--rotate4 '{}': expected PLANE:DEGREES with a plane of two axes, e.g. xw:30", item));
    std::pair<int, int> p;
    try {
      p = parse_axis_pair(std::string_view(item).substr(0, colon));
    } catch (const ArgumentError& e) {
      throw ArgumentError(fmt::format("--rotate4 '{}': {}", item, e.what()));
    }
    const auto [i, j] = p;
    if (i >= n || j >= n)
      throw ArgumentError(fmt::format("--rotate4 '{}': the mesh lives in R^{}, so axes go up to {}",
                                      item, n, axis_name(n - 1)));
    rotate_rows(r, i, j, parse_degrees(item, item.substr(colon + 1), "--rotate4"));
  }
}

Mat3 parse_turn(const std::string& spec) {
  Mat3 t = Mat3::Identity();
  for (const std::string& item : split_items(spec)) {
    const auto colon = item.find(':');
    const int axis =
        colon == std::string::npos ? -1 : parse_axis(std::string_view(item).substr(0, colon));
    if (axis < 0 || axis > 2)
      throw ArgumentError(
          fmt::format("--turn '{}': expected AXIS:DEGREES with AXIS x, y or z, e.g. x:-30", item));
    const double a = parse_degrees(item, item.substr(colon + 1), "--turn");
    t = Eigen::AngleAxisd(a, Vec3::Unit(axis)).toRotationMatrix() * t;
  }
  return t;
}

Mat3 default_turn() {
  return (Eigen::AngleAxisd(30 * M_PI / 180, Vec3::UnitY()) *
          Eigen::AngleAxisd(25 * M_PI / 180, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace sw::render
