#pragma once
// Drawing/view options shared by the GUI-side subcommands (render, figure, walk, view), so
// every command spells them the same way.
#include "../command.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/render/renderer.hpp>

#include <memory>
#include <string>

namespace sw::cli {

struct RenderFlags {
  std::string size = "1024x768";
  bool smooth = false, wireframe = false, no_surface = false, depth = false, tubes = false;
  bool no_marker = false, no_bar = false, treadmill = false;
  std::string projection = "perspective";
  double eye4 = 4.0, distance = 2.8, opacity = 1.0, fov = 40.0;
  std::string title;

  void add(CLI::App& a) {
    a.add_option("--size", size, "image size WxH")->capture_default_str();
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
    a.add_option("--distance", distance, "3D camera distance (object radii)")
        ->check(CLI::Range(0.01, 1e6))
        ->capture_default_str();
    a.add_option("--fov", fov, "vertical field of view, degrees")
        ->check(CLI::Range(1.0, 170.0))
        ->capture_default_str();
    a.add_option("--opacity", opacity, "surface opacity 0..1")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    a.add_option("--title", title, "caption at the top left");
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
    return d;
  }
};

}  // namespace sw::cli
