#pragma once
// Drawing/view options shared by the GUI-side subcommands (render, figure, walk, view), so
// every command spells them the same way.
#include "../command.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/view.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace sw::cli {

/// Projective plane (yz, xz, xy, x²−y²) seen through P_α = (yz, xy, cos α·xz + sin α·(x²−y²)):
/// rows x = e0, y = e2, gaze = cos α e1 + sin α e3, hidden w = the orthogonal mix
/// (shapes/projective.hpp); α = 0 is Steiner's Roman surface, α = π/2 the cross-cap.
inline Mat projective_frame(double alpha) {
  Mat r = Mat::Zero(4, 4);
  r(0, 0) = 1;
  r(1, 2) = 1;
  r(2, 1) = std::cos(alpha), r(2, 3) = std::sin(alpha);
  r(3, 1) = -std::sin(alpha), r(3, 3) = std::cos(alpha);
  return r;
}

/// "white", "black", "gray"/"grey" or "#rrggbb". \throw ArgumentError naming the choices
inline render::Rgba parse_background(const std::string& s) {
  if (s == "white") return {1, 1, 1, 1};
  if (s == "black") return {0, 0, 0, 1};
  if (s == "gray" || s == "grey") return {0.5f, 0.5f, 0.5f, 1};
  unsigned v = 0;
  if (s.size() == 7 && s[0] == '#' &&
      s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos &&
      std::sscanf(s.c_str() + 1, "%x", &v) == 1)
    return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1};
  throw ArgumentError(fmt::format("--background '{}': expected white, black, gray or #rrggbb", s));
}

/// View and look options shared by `render` and `figure`: the 4D orientation, the projective
/// plane's α, the 3D turn, background, colour map and x-ray.
struct LookFlags {
  std::string rotate4, turn, background = "white", colormap = "coolwarm";
  bool transparent = false, no_xray = false;
  double alpha_deg = 0;
  CLI::Option* alpha_opt = nullptr;
  CLI::Option* turn_opt = nullptr;

  /// \param xray offer --no-xray (the x-ray shows a walker; figures have none to show)
  void add(CLI::App& a, bool xray = true) {
    a.add_option("--rotate4", rotate4,
                 "4D orientation: plane rotations of the view frame in order, e.g. xw:30,yw:-15 "
                 "(axes x y z w or row numbers)");
    alpha_opt = a.add_option("--alpha", alpha_deg,
                             "projective-plane: the projection angle alpha in degrees (0: Roman "
                             "surface, 90: cross-cap; Figure 10 uses 45)");
    alpha_opt->check(CLI::Range(-360.0, 360.0));
    turn_opt = a.add_option("--turn", turn,
                            "3D view: turns about the screen axes in order, e.g. x:-30,y:35 "
                            "(default for a whole object: x:25,y:30)");
    a.add_option("--background", background, "background: white, black, gray or #rrggbb")
        ->capture_default_str();
    a.add_flag("--transparent", transparent, "transparent background (PNG alpha)");
    a.add_option("--colormap", colormap, "4D depth colours: coolwarm, viridis or bwr")
        ->capture_default_str();
    if (xray)
      a.add_flag("--no-xray", no_xray,
                 "do not show the walker, trail and paths through the sheets that hide them");
    else
      no_xray = true;
  }
  /// Check what can be checked before loading anything.
  void validate() const {
    parse_background(background);
    render::parse_colormap(colormap);
    if (!turn.empty()) render::parse_turn(turn);
  }
  /// \pre validate() passed. \param mesh_spec the MESH argument \param own_frame whether the
  /// frame came from the user (--frame): then --alpha, which replaces it, is refused
  void apply_frame(ViewFrame& f, const std::string& mesh_spec, bool own_frame) const {
    if (alpha_opt && alpha_opt->count()) {
      std::error_code ec;
      const bool shape =
          mesh_spec.rfind("projective-plane", 0) == 0 && !std::filesystem::exists(mesh_spec, ec);
      if (!shape || f.dimension() != 4)
        throw ArgumentError(fmt::format(
            "--alpha applies to the built-in projective-plane only, not to '{}'", mesh_spec));
      if (own_frame) throw ArgumentError("--alpha and --frame both set the 4D view: give one");
      f.rotation = projective_frame(alpha_deg * M_PI / 180.0);
    }
    if (!rotate4.empty()) {
      if (f.dimension() < 4)
        throw ArgumentError(fmt::format(
            "--rotate4: the mesh lives in R^{}; 4D rotations need R^4 or more", f.dimension()));
      render::apply_rotate4(f.rotation, rotate4);
    }
  }
  /// \param whole_object no walker frame: the default turn applies unless --turn is given
  void apply_view(render::ViewOptions& v, bool whole_object) const {
    if (!turn.empty())
      v.turn = render::parse_turn(turn);
    else if (whole_object)
      v.turn = render::default_turn();
  }
  void apply_draw(render::DrawOptions& d) const {
    d.background = parse_background(background);
    if (transparent) d.background = {0, 0, 0, 0};
    d.colormap = render::parse_colormap(colormap);
    d.xray = !no_xray;
  }
};

struct RenderFlags {
  std::string size = "1024x768";
  bool smooth = false, wireframe = false, no_surface = false, depth = false, tubes = false;
  bool no_marker = false, no_bar = false, treadmill = false;
  std::string projection = "perspective";
  double eye4 = 4.0, distance = 2.8, opacity = 1.0, fov = 40.0;
  std::string title;
  CLI::Option* distance_opt = nullptr;
  LookFlags look;

  /// Whether --distance was given (else the camera distance is fitted to the object).
  bool distance_given() const { return distance_opt && distance_opt->count() > 0; }

  void add(CLI::App& a) {
    a.add_option("--size", size, "image size WxH (each side up to 8192)")->capture_default_str();
    a.add_flag("--smooth", smooth, "smooth shading (per-vertex tangent planes)");
    a.add_flag("--wireframe", wireframe, "draw the mesh edges");
    a.add_flag("--no-surface", no_surface, "paths only (panels b of Figures 8-10)");
    a.add_flag("--depth-color", depth,
               "colour by 4D depth w: blue near -> red far, with a colour bar");
    a.add_flag("--tubes", tubes, "paths as shaded tubes instead of lines");
    a.add_flag("--no-marker", no_marker, "hide the interest-point marker");
    a.add_flag("--no-colorbar", no_bar, "hide the depth colour bar");
    a.add_flag("--treadmill", treadmill,
               "treadmill orientation (facet plane = floor), else screen");
    a.add_option("--projection", projection, "4D->3D projection: perspective|orthographic")
        ->check(CLI::IsMember({"perspective", "orthographic"}))
        ->capture_default_str();
    a.add_option("--eye4", eye4, "4D eye distance (object radii)")
        ->check(CLI::Range(0.05, 1e6))
        ->capture_default_str();
    distance_opt =
        a.add_option("--distance", distance,
                     "3D camera distance (object radii); default: fitted so nothing is clipped");
    distance_opt->check(CLI::Range(0.01, 1e6));
    a.add_option("--fov", fov, "vertical field of view, degrees")
        ->check(CLI::Range(1.0, 170.0))
        ->capture_default_str();
    a.add_option("--opacity", opacity, "surface opacity 0..1")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    a.add_option("--title", title, "caption at the top left");
    look.add(a);
  }
  render::ViewOptions view() const {
    render::ViewOptions v;
    v.projection = projection == "orthographic" ? render::Projection4D::kOrthographic
                                                : render::Projection4D::kPerspective;
    v.eye4d = eye4;
    v.distance = distance;
    v.fov_deg = fov;
    v.orientation = treadmill ? render::Orientation::kTreadmill : render::Orientation::kScreen;
    return v;
  }
  render::DrawOptions draw() const {
    render::DrawOptions d;
    d.shading = smooth ? render::Shading::kSmooth : render::Shading::kFlat;
    d.wireframe = wireframe;
    d.surface = !no_surface;
    d.depth_color = depth;
    d.paths_depth_color = depth && no_surface;
    d.tubes = tubes;
    d.marker = !no_marker;
    d.color_bar = !no_bar;
    d.opacity = float(opacity);
    d.title = title;
    look.apply_draw(d);
    return d;
  }
};

}  // namespace sw::cli
