#pragma once
/// \file picture.hpp
/// The picture policy: what one image of a mesh shows unless the user says otherwise, and every
/// option a user may change, defined once for `spacewalk render`, `spacewalk figure`, Python's
/// render() and the viewer.
///
/// The defaults, for an image of the whole object (no walker's frame): the identity frame
/// centred on the object's bounding box, turned by default_turn() so that no axis points at
/// the eye (or, where that sees the object nearly edge-on, the oblique turn that shows most of
/// it: oblique.hpp); the camera distance fitted so that nothing is clipped and the colour bar and
/// the title keep clear of the object; every tetrahedron of a 3-manifold drawn; no marker; and, for
/// N ≥ 4, colour by 4D depth (default_depth_color), so that a first picture of an R^4 object shows
/// its fourth dimension. With a walker's frame: that frame (in R^3 turned so the eye is outside the
/// object), its face highlighted, the marker at the interest point.
///
/// Options are named once in picture_options(): the keyword of Python's render(), the flags of
/// the command line (`--depth-color` / `--no-depth-color`), the kind of value and its range,
/// the help text. set_picture_option() checks a value and stores it, with the same words for
/// every front end.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/render/colormap.hpp>
#include <spacewalk/render/cutaway.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/view.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sw::render {

/// \var kPictureWidth
/// Image width of a picture unless one is given.
inline constexpr int kPictureWidth = 1024,
                     kPictureHeight = 768;  ///< image height of a picture unless one is given

/// Depth colour unless the user turns it off: on in R^4 and beyond (the fourth dimension is
/// what a picture of such an object must show), off in R^3, where there is no depth w.
/// \param ambient_dimension  N
/// \return whether depth colour is on unless the user says otherwise
inline bool default_depth_color(int ambient_dimension) {
  return ambient_dimension >= 4;
}

/// What a user may choose about one picture. Unset optionals follow the policy (file comment).
struct PictureOptions {
  /// \var width
  /// image width in pixels
  int width = kPictureWidth, height = kPictureHeight;  ///< image height in pixels
  bool surface = true;                                 ///< draw the simplices (else the paths only)
  bool wireframe = false;                              ///< the edges of the mesh
  bool smooth = false;  ///< smooth shading from per-vertex tangent planes
  bool tubes = false;   ///< paths as shaded tubes
  /// 3-manifolds: the cut-away's radius, object radii (cutaway.hpp); unset: no cut-away
  std::optional<double> cut;
  CutShape cut_shape = CutShape::kBall;  ///< 3-manifolds: what the cut-away keeps
  bool slice = false;  ///< 3-manifolds: the slice across the gaze instead of the volume
  std::optional<bool> depth_color;        ///< unset: default_depth_color(N)
  std::optional<bool> paths_depth_color;  ///< unset: with depth colour, when there is no surface
  std::optional<bool> marker;             ///< unset: with a walker's frame only
  bool color_bar = true;                  ///< with depth colour: the labelled bar
  bool xray = true;        ///< the walker, trail and paths shown dimmed through hiding sheets
  bool treadmill = false;  ///< treadmill orientation (§5) instead of screen
  bool keep_side = false;  ///< R^3: keep the frame's gaze sign instead of looking from outside
  Projection4D projection = Projection4D::kPerspective;  ///< 4D → 3D: perspective or orthographic
  double eye4 = 4.0;                                     ///< 4D eye distance, object radii
  std::optional<double> distance;  ///< camera distance, object radii; unset: fitted
  double fov = 40.0;               ///< vertical field of view, degrees
  double opacity = 1.0;            ///< surface opacity, 0..1
  std::string title;               ///< caption at the top left (empty: none)
  std::string rotate4;             ///< plane rotations of the 4D view frame (apply_rotate4)
  std::string turn;             ///< 3D turn (parse_turn); empty: default_turn() for a whole object
  std::optional<double> alpha;  ///< projective-plane projection angle, degrees
  Rgba background{1, 1, 1, 1};  ///< background colour (parse_background())
  bool transparent = false;     ///< transparent background (PNG alpha)
  ColorMap colormap = ColorMap::kCoolwarm;  ///< the depth colour map
  /// Far surface coarser where no vertex leaves it by more than this many pixels (0: every
  /// triangle; DrawOptions::detail_px)
  double detail = 1.0;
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
  OptionKind kind;       ///< the kind of value it takes
  /// \var lo
  /// kInteger, kNumber: the smallest valid value
  double lo, hi;         ///< kInteger, kNumber: the largest valid value
  const char* help;      ///< one line, with the default
  const char* off_help;  ///< help of off_flag (null: none)
  /// Also an option of `spacewalk figure`: how the picture is looked at, not what it shows.
  bool look;
};

/// Every picture option, in the order help lists them.
/// \return the options (one static list)
const std::vector<PictureOption>& picture_options();

/// The option called `name` (Python keyword), or null.
/// \param name  the Python keyword
/// \return its entry in picture_options(), or nullptr
const PictureOption* find_picture_option(std::string_view name);

/// Check `value` for option `name` and store it in `o`.
/// \param shown  the option as the user wrote it ("--fov", "fov"), for the message
/// \throw ArgumentError naming `shown` and the problem: unknown option, wrong kind of value,
///        out of range, an unknown word (background, colour map, projection), a malformed
///        turn, rotation or size
/// \param o      the options, changed
/// \param name   the option's name (Python keyword)
/// \param value  the value as the front end has it
void set_picture_option(PictureOptions& o, std::string_view name, const OptionValue& value,
                        const std::string& shown);

/// "white", "black", "gray"/"grey" or "#rrggbb". \throw ArgumentError naming the choices
/// \param s  the colour's name or hex code
/// \return the opaque colour
Rgba parse_background(const std::string& s);

/// Frame of the projective plane (yz, xz, xy, x²−y²) seen through
/// P_α = (yz, xy, cos α·xz + sin α·(x²−y²)): rows x = e0, y = e2, gaze = cos α e1 + sin α e3,
/// hidden w = the orthogonal mix (shapes/projective.hpp); α = 0 is Steiner's Roman surface,
/// α = π/2 the cross-cap. \param alpha radians
/// \return the 4×4 frame (rows x, y, gaze, w)
Mat projective_frame(double alpha);

/// The 4D orientation the options ask for, applied to `f`: --alpha (which replaces the
/// frame) and --rotate4.
/// \param mesh_spec  the mesh as the user named it: --alpha applies to the built-in
///                   projective-plane only
/// \param own_frame  the frame is the user's (then --alpha, which replaces it, is refused)
/// \throw ArgumentError when an option does not apply
/// \param o          the options (alpha, rotate4)
/// \param f          the frame, changed
void apply_look_frame(const PictureOptions& o, ViewFrame& f, const std::string& mesh_spec,
                      bool own_frame);
/// The look of the image the options ask for, applied to `d`: background, transparency,
/// colour map, x-ray.
/// \param o  the options
/// \param d  the draw options, changed
void apply_look_draw(const PictureOptions& o, DrawOptions& d);

/// A picture ready to draw (Renderer::render_image).
struct Picture {
  SceneState scene;  ///< the frame, face and marker
  ViewOptions view;  ///< projection and camera
  DrawOptions draw;  ///< what is drawn and how
  /// \var width
  /// image width in pixels
  int width = kPictureWidth, height = kPictureHeight;  ///< image height in pixels
};

/// The picture the options ask for, by the policy (file comment).
/// \param r          the renderer, its mesh and any paths set (the fit and the colour bar
///                   depend on them)
/// \param mesh_spec  the mesh as the user named it (for --alpha and messages)
/// \param frame      a walker's view frame, or null for the whole object
/// \param frame_face the simplex that frame stands on (-1: none)
/// \throw ArgumentError for a frame of another dimension, a face out of range, or an option
///        that does not apply to the mesh
/// \param o          the user's choices
/// \return the scene, view, draw options and size
Picture make_picture(Renderer& r, const PictureOptions& o, const std::string& mesh_spec,
                     const ViewFrame* frame = nullptr, Index frame_face = -1);

/// Check that paths can be drawn over a mesh in R^n.
/// \param source  where they came from (a file name, "paths"), for the message
/// \throw ArgumentError when a path lives in another dimension
/// \param paths   the paths
/// \param n       the mesh's N
void check_picture_paths(const std::vector<Polyline>& paths, int n, const std::string& source);

/// What render_picture() gives back besides the image.
struct PictureResult {
  Image image;      ///< the picture
  std::string svg;  ///< the paths as SVG, when asked for
};

/// The whole picture in one call: a renderer for `mesh`, the paths, make_picture, the image.
/// \param with_svg  also write the paths as SVG (Renderer::paths_svg)
/// \pre a current GL context (make_headless_context)
/// \throw as make_picture and check_picture_paths
/// \param mesh        the complex
/// \param mesh_spec   the mesh as the user named it
/// \param o           the user's choices
/// \param frame       a walker's view frame, or null for the whole object
/// \param frame_face  the simplex that frame stands on (-1: none)
/// \param paths       paths to draw over the mesh, in its R^N
/// \return the image and, with_svg, the SVG
PictureResult render_picture(const SimplicialComplex& mesh, const std::string& mesh_spec,
                             const PictureOptions& o, const ViewFrame* frame = nullptr,
                             Index frame_face = -1, const std::vector<Polyline>& paths = {},
                             bool with_svg = false);

}  // namespace sw::render
