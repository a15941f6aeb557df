// `spacewalk render MESH -o OUT.png|.jpg`: one headless image through EGL, with the same renderer
// as the viewer ("Headless").
#include "../command.hpp"
#include "render_options.hpp"

#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/walk/mesh_record.hpp>

#include <fmt/format.h>

#include <cstdio>

namespace {

struct RenderArgs {
  std::string mesh, paths, frame, out, svg;
  sw::Index face = -1;
  bool force = false, quiet = false, keep_side = false;
  sw::cli::WeldOption weld;
  sw::cli::RenderFlags flags;
};

SW_COMMAND(
    "render", "Render a mesh (and paths) to a PNG or JPEG without a display (EGL)", 60,
    ([](CLI::App& a) {
      auto o = std::make_shared<RenderArgs>();
      a.add_option("mesh", o->mesh, "mesh file or built-in shape spec (e.g. torus, spun-trefoil)")
          ->required();
      a.add_option("--paths", o->paths, "geodesics to draw: JSON of `spacewalk trace` or `family`");
      a.add_option("--frame", o->frame,
                   "view frame JSON: {rotation, origin, face} or a trace JSON (its final frame); "
                   "default: the identity frame centred on the object");
      a.add_option("--face", o->face, "simplex to highlight (default: the frame file's face)");
      a.add_option("-o,--output", o->out,
                   "output image; the format follows the extension: .png, .jpg or .jpeg")
          ->required();
      sw::cli::add_force_flag(a, o->force, "OUT");
      sw::cli::add_weld_option(a, o->weld);
      a.add_flag("--keep-side", o->keep_side,
                 "R^3: keep the frame's gaze sign (default: look from outside)");
      a.add_flag("-q,--quiet", o->quiet, "print nothing on success");
      a.add_option("--svg", o->svg,
                   "also write the paths as SVG polylines, projected as in the image");
      o->flags.add(a);
      return [o]() -> int {
        int w = 0, h = 0;
        sw::render::parse_size(o->flags.size, w, h);
        o->flags.look.validate();
        sw::render::check_image_path(o->out, o->force);  // before any time is spent
        if (!o->svg.empty()) {
          sw::render::check_svg_path(o->svg, o->force);
          if (o->paths.empty())
            throw sw::ArgumentError(fmt::format("{}: --svg draws the paths; give --paths", o->svg));
        }
        if (o->flags.look.transparent &&
            sw::render::image_format(o->out) != sw::render::ImageFormat::kPng)
          throw sw::ArgumentError(
              fmt::format("{}: --transparent needs a .png (JPEG has no alpha channel)", o->out));
        sw::OpenOptions oo;
        oo.build = sw::cli::build_options(o->weld);
        sw::SimplicialComplex mesh = sw::open_mesh(o->mesh, oo);
        // Paths and frames walked on another mesh are refused before anything is drawn.
        if (!o->paths.empty()) sw::walk::check_walked_on(o->paths, "paths", mesh, o->mesh);
        if (!o->frame.empty()) sw::walk::check_walked_on(o->frame, "a frame", mesh, o->mesh);
        auto ctx = sw::render::make_headless_context();
        sw::render::Renderer r;
        r.set_mesh(mesh);
        sw::render::SceneState s;
        sw::render::DrawOptions d = o->flags.draw();
        if (!o->frame.empty()) {
          s.frame = sw::render::read_frame_json(o->frame, s.face);
          if (s.frame.dimension() != mesh.ambient_dimension())
            throw sw::ArgumentError(fmt::format("{}: frame is {}x{} but the mesh lives in R^{}",
                                                o->frame, s.frame.dimension(), s.frame.dimension(),
                                                mesh.ambient_dimension()));
        } else {
          s.frame = sw::ViewFrame::identity(mesh.ambient_dimension());
          s.frame.origin = r.center();
          d.marker = false;   // no walker: the centre of the object is not an interest point
          d.near_radius = 0;  // and a 3-manifold is shown whole
        }
        // A walker's frame may have its gaze pointing out of the object (the sign of a facet
        // normal is arbitrary); in R^3 look from outside, as the viewer does, unless asked not to.
        if (!o->frame.empty() && !o->keep_side && s.frame.dimension() == 3 &&
            s.frame.rotation.row(2).dot(r.center() - s.frame.origin) < 0) {
          s.frame.rotation.row(1) *= -1;
          s.frame.rotation.row(2) *= -1;
        }
        o->flags.look.apply_frame(s.frame, o->mesh, !o->frame.empty());
        sw::render::ViewOptions view = o->flags.view();
        o->flags.look.apply_view(view, o->frame.empty());
        if (o->face >= 0) s.face = o->face;
        if (!o->paths.empty()) {
          auto paths = sw::render::read_paths_json(o->paths);
          if (!paths.empty() && paths.front().dimension != mesh.ambient_dimension())
            throw sw::ArgumentError(fmt::format("{}: paths are in R^{} but the mesh lives in R^{}",
                                                o->paths, paths.front().dimension,
                                                mesh.ambient_dimension()));
          r.set_paths(paths);
        }
        if (!o->flags.distance_given()) r.fit_view(s, view, d, w, h);
        sw::render::Image img = r.render_image(s, view, d, w, h);
        sw::render::write_image(o->out, img, o->force);
        if (!o->svg.empty()) sw::render::write_svg(o->svg, r.paths_svg(s, view, d, w, h), o->force);
        if (!o->quiet)
          std::printf("wrote %s%s%s (%dx%d, %s)\n", o->out.c_str(), o->svg.empty() ? "" : " and ",
                      o->svg.c_str(), w, h, ctx->description().c_str());
        return 0;
      };
    }));

}  // namespace
