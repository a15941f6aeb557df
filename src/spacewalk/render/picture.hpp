#pragma once
/// \file picture.hpp
/// The picture policy: what one image of a mesh shows unless the user says otherwise, and every
/// option a user may change, defined once for `spacewalk render`, `spacewalk figure`, Python's
/// render() and the viewer.
///
/// The defaults, for an image of the whole object (no walker's frame): the identity frame
/// centred on the object's bounding box, turned by default_turn() so that no axis points at
/// the eye; the camera distance fitted so that nothing is clipped and the colour bar and the
/// title keep clear of the object; every tetrahedron of a 3-manifold drawn; no marker; and,
/// for N ≥ 4, colour by 4D depth (default_depth_color), so that a first picture of an R^4
/// object shows its fourth dimension. With a walker's frame: that frame (in R^3 turned so the
/// eye is outside the object), its face highlighted, the marker at the interest point.
///
/// Options are named once in picture_options(): the keyword of Python's render(), the flags of
/// the command line (`--depth-color` / `--no-depth-color`), the kind of value and its range,
/// the help text. set_picture_option() checks a value and stores it, with the same words for
/// every front end.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/render/colormap.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/view.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sw::render {

/// Image size of a picture unless one is given.
inline constexpr int kPictureWidth = 1024, kPictureHeight = 768;

/// Depth colour unless the user turns it off: on in R^4 and beyond (the fourth dimension is
/// what a picture of such an object must show), off in R^3, where there is no depth w.
inline bool default_depth_color(int ambient_dimension) {
  return ambient_dimension >= 4;
}

/// What a user may choose about one picture. Unset optionals follow the policy (file comment).
struct PictureOptions {
  int width = kPictureWidth, height = kPictureHeight;
  bool surface = true;  ///< draw the simplices (else the paths only)
  bool wireframe = false;
  bool smooth = false;                    ///< smooth shading from per-vertex tangent planes
  bool tubes = false;                     ///< paths as shaded tubes
  std::optional<bool> depth_color;        ///< unset: default_depth_color(N)
  std::optional<bool> paths_depth_color;  ///< unset: with depth colour, when there is no surface
  std::optional<bool> marker;             ///< unset: with a walker's frame only
  bool color_bar = true;
  bool xray = true;  ///< the walker, trail and paths shown dimmed through hiding sheets
  bool treadmill = false;
  bool keep_side = false;  ///< R^3: keep the frame's gaze sign instead of looking from outside
  Projection4D projection = Projection4D::kPerspective;
  double eye4 = 4.0;               ///< 4D eye distance, object radii
  std::optional<double> distance;  ///< camera distance, object radii; unset: fitted
  double fov = 40.0;               ///< vertical field of view, degrees
  double opacity = 1.0;
  std::string title;
  std::string rotate4;          ///< plane rotations of the 4D view frame (apply_rotate4)
  std::string turn;             ///< 3D turn (parse_turn); empty: default_turn() for a whole object
  std::optional<double> alpha;  ///< projective-plane projection angle, degrees
  Rgba background{1, 1, 1, 1};
  bool transparent = false;  ///< transparent background (PNG alpha)
  ColorMap colormap = ColorMap::kCoolwarm;
  Index face = -1;  ///< simplex to highlight; -1: the frame's face
};

/// The kind of value an option takes.
enum class OptionKind {
  kFlag,     ///< on / off
  kInteger,  ///< a whole number in [lo, hi]
  kNumber,   ///< a finite number in [lo, hi]
  kText,     ///< a word or spec the option parses
};

/// A value as a front end hands it over: a flag, a number, or text.
using OptionValue = std::variant<bool, double, std::string>;

/// One picture option as every front end spells it.
struct PictureOption {
  const char* name;      ///< Python keyword (snake_case) and the name in messages
  const char* flag;      ///< command-line flag that sets it, e.g. "--depth-color"; null: none
  const char* off_flag;  ///< command-line flag that turns a flag off, e.g. "--no-depth-color"
  OptionKind kind;
  double lo, hi;         ///< kInteger, kNumber: the valid range
  const char* help;      ///< one line, with the default
  const char* off_help;  ///< help of off_flag (null: none)
  /// Also an option of `spacewalk figure`: how the picture is looked at, not what it shows.
  bool look;
};

/// Every picture option, in the order help lists them.
const std::vector<PictureOption>& picture_options();

/// The option called `name` (Python keyword), or null.
const PictureOption* find_picture_option(std::string_view name);

/// Check `value` for option `name` and store it in `o`.
/// \param shown  the option as the user wrote it ("--fov", "fov"), for the message
/// \throw ArgumentError naming `shown` and the problem: unknown option, wrong kind of value,
///        out of range, an unknown word (background, colour map, projection), a malformed
///        turn, rotation or size
void set_picture_option(PictureOptions& o, std::string_view name, const OptionValue& value,
                        const std::string& shown);

/// "white", "black", "gray"/"grey" or "#rrggbb". \throw ArgumentError naming the choices
Rgba parse_background(const std::string& s);

/// Frame of the projective plane (yz, xz, xy, x²−y²) seen through
/// P_α = (yz, xy, cos α·xz + sin α·(x²−y²)): rows x = e0, y = e2, gaze = cos α e1 + sin α e3,
/// hidden w = the orthogonal mix (shapes/projective.hpp); α = 0 is Steiner's Roman surface,
/// α = π/2 the cross-cap. \param alpha radians
Mat projective_frame(double alpha);

/// The 4D orientation the options ask for, applied to `f`: --alpha (which replaces the
/// frame) and --rotate4.
/// \param mesh_spec  the mesh as the user named it: --alpha applies to the built-in
///                   projective-plane only
/// \param own_frame  the frame is the user's (then --alpha, which replaces it, is refused)
/// \throw ArgumentError when an option does not apply
void apply_look_frame(const PictureOptions& o, ViewFrame& f, const std::string& mesh_spec,
                      bool own_frame);
/// The look of the image the options ask for, applied to `d`: background, transparency,
/// colour map, x-ray.
void apply_look_draw(const PictureOptions& o, DrawOptions& d);

/// A picture ready to draw (Renderer::render_image).
struct Picture {
  SceneState scene;
  ViewOptions view;
  DrawOptions draw;
  int width = kPictureWidth, height = kPictureHeight;
};

/// The picture the options ask for, by the policy (file comment).
/// \param r          the renderer, its mesh and any paths set (the fit and the colour bar
///                   depend on them)
/// \param mesh_spec  the mesh as the user named it (for --alpha and messages)
/// \param frame      a walker's view frame, or null for the whole object
/// \param frame_face the simplex that frame stands on (-1: none)
/// \throw ArgumentError for a frame of another dimension, a face out of range, or an option
///        that does not apply to the mesh
Picture make_picture(Renderer& r, const PictureOptions& o, const std::string& mesh_spec,
                     const ViewFrame* frame = nullptr, Index frame_face = -1);

/// Check that paths can be drawn over a mesh in R^n.
/// \param source  where they came from (a file name, "paths"), for the message
/// \throw ArgumentError when a path lives in another dimension
void check_picture_paths(const std::vector<Polyline>& paths, int n, const std::string& source);

/// What render_picture() gives back besides the image.
struct PictureResult {
  Image image;
  std::string svg;  ///< the paths as SVG, when asked for
};

/// The whole picture in one call: a renderer for `mesh`, the paths, make_picture, the image.
/// \param with_svg  also write the paths as SVG (Renderer::paths_svg)
/// \pre a current GL context (make_headless_context)
/// \throw as make_picture and check_picture_paths
PictureResult render_picture(const SimplicialComplex& mesh, const std::string& mesh_spec,
                             const PictureOptions& o, const ViewFrame* frame = nullptr,
                             Index frame_face = -1, const std::vector<Polyline>& paths = {},
                             bool with_svg = false);

}  // namespace sw::render
