#pragma once
/// \file view.hpp
/// From the walker's view frame to the screen (CPU mirror of the renderer's shaders).
///
/// The chain, per vertex V in R^N (paper §3, §5):
///  1. view coordinates v = R (V − P) with the N×N frame R (rows x, y, z = gaze, w, …) and
///     the interest point P (sw::ViewFrame). Only rows x, y, z, w are needed for display; the
///     hidden axes beyond w are dropped (orthographic in them).
///  2. 4D → 3D: perspective from a 4D eye on the −w axis at distance e (q = v_xyz · e/(e+w))
///     or orthographic (q = v_xyz). "4D depth" is w: small = near (blue), large = far (red),
///     the colouring of Figures 9–10.
///  3. the 3D camera in the projection volume: in **screen** orientation the eye looks along
///     the gaze z at the x–y plane that holds the current facet ("gravity pulling us in the
///     gaze direction", §5); in **treadmill** orientation the x–y plane is the floor seen from
///     above at a pitch angle, walking forward (+y) goes into the picture.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/linalg.hpp>

#include <string>

namespace sw::render {

/// How 4D is projected to 3D (step 2): perspective from the 4D eye, or orthographic.
enum class Projection4D { kPerspective, kOrthographic };
/// Where the projection volume's x–y plane is shown (step 3, §5): the screen, or the floor.
enum class Orientation { kScreen, kTreadmill };

/// Smallest allowed e + w, relative to e, before a vertex counts as at the 4D eye (clamped:
/// points behind the 4D eye are pushed to a huge but finite scale rather than flipped).
inline constexpr double kMinEyeDenominator = 1e-3;

/// How the walking or global view is projected and seen.
struct ViewOptions {
  Projection4D projection = Projection4D::kPerspective;  ///< 4D → 3D: perspective or orthographic
  double eye4d = 4.0;     ///< 4D eye distance from P along −w, in object radii
  double distance = 2.8;  ///< 3D camera distance from the interest point, in object radii
  double fov_deg = 40.0;  ///< vertical field of view of the 3D camera
  Orientation orientation = Orientation::kScreen;  ///< screen or treadmill
  double treadmill_pitch_deg = 55.0;  ///< treadmill: how far the camera looks down at the floor
  Mat3 turn = Mat3::Identity();       ///< extra 3D rotation of the projection volume (rolling ball)
  /// Where the view centre sits on the image, in normalised device units (−1..1; 0 = the
  /// middle): moves the picture clear of a colour bar (x < 0) or a title (y < 0).
  /// \var shift_x
  /// horizontal shift (x < 0: left)
  double shift_x = 0.0, shift_y = 0.0;  ///< vertical shift (y < 0: down)
};

/// The 3D camera of a view, in absolute units (object radius applied).
struct Camera {
  Mat4 view = Mat4::Identity();  ///< projection-volume coordinates q → eye coordinates
  Mat4 proj = Mat4::Identity();  ///< eye → clip
  double eye4 = 4.0;             ///< absolute 4D eye distance
  bool perspective4 = true;      ///< 4D perspective (false: orthographic)
};

/// The orientation's map of the projection volume (x, y, z = gaze) into the GL world (x right,
/// y up, z towards the viewer), before the camera's pitch and the rolling ball. Screen: the
/// gaze goes into the screen; treadmill: the x–y plane is the floor, +y forward, the gaze z
/// pointing down like gravity (§5). A reflection (det −1): view coordinates are left-handed
/// in GL's right-handed world.
/// \param o  screen or treadmill
/// \return the 3×3 map
Mat3 orientation_matrix(Orientation o);

/// Haptic device coordinates (x right, y up, z away from the user: the screen orientation's
/// view axes, in the room rather than the tilted picture) → view coordinates of the
/// orientation (§5: in treadmill orientation "down" on the device is the gaze z, into the
/// floor). Always a rotation; forces go back to the device with its transpose.
/// \param o  screen or treadmill
/// \return the 3×3 rotation
Mat3 device_to_view(Orientation o);

/// \param radius  object radius (bounding sphere), > 0
/// \param aspect  viewport width / height, > 0
/// Build the 3D camera of a view.
/// \param v       projection, distances, field of view, orientation, turn and shift
/// \return the camera
Camera make_camera(const ViewOptions& v, double radius, double aspect);

/// Steps 1–2 for one ambient point: (q_x, q_y, q_z, w) — projected 3D point and 4D depth.
/// \param f    the view frame
/// \param cam  the camera (its 4D eye)
/// \param p    a point of R^N
/// \return (q_x, q_y, q_z, w)
Vec4 project_to_volume(const ViewFrame& f, const Camera& cam, const Eigen::Ref<const Vec>& p);

/// Whole chain: normalised device coordinates (x, y in [−1,1] on screen, z depth) and clip w.
/// \return false when the point is behind the 3D camera
/// \param f    the view frame
/// \param cam  the camera
/// \param p    a point of R^N
/// \param ndc  set to its normalised device coordinates (when in front of the camera)
bool project_to_ndc(const ViewFrame& f, const Camera& cam, const Eigen::Ref<const Vec>& p,
                    Vec3& ndc);

/// The frame rotation in the plane of rows i and j (core/frame.hpp), the elementary move of
/// the 4D rolling ball.
using sw::rotate_rows;

/// Apply `spec`, a comma-separated list of plane rotations "AB:DEG" (AB an axis pair of
/// core/axes.hpp: x, y, z, w, v, …, e<k> or a digit 0–9 for the frame row; e.g.
/// "xw:30,yw:-15"), in order to the rows of the N×N frame rotation `r` (rotate_rows).
/// Rotating x toward w brings the hidden fourth axis into view.
/// \throw ArgumentError naming the bad item (unknown axis, axis >= N, same axis twice,
/// angle not a finite number)
/// \param r     the N×N rotation, changed in place
/// \param spec  the rotations
void apply_rotate4(Mat& r, const std::string& spec);

/// A 3D turn of the projection volume from "x:DEG,y:DEG,z:DEG" (any subset, in order; each a
/// rotation about that screen axis).
/// \throw ArgumentError naming the bad item
/// \param spec  the turns
/// \return their product, the first applied first
Mat3 parse_turn(const std::string& spec);

/// The default 3D view of a whole object: turned 25° about the screen x axis, then 30° about
/// the vertical, so that no coordinate axis points at the eye (an axis-aligned view shows a torus
/// as a flat ring and a spun surface edge-on).
/// \return the 3×3 rotation
Mat3 default_turn();

}  // namespace sw::render
