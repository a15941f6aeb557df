// `spacewalk render MESH -o OUT.png|.jpg`: one headless image through EGL, with the same renderer
// as the viewer ("Headless").
#include "../command.hpp"
#include "render_options.hpp"

#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/picture.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/walk/mesh_record.hpp>

#include <fmt/format.h>

#include <cstdio>
#include <optional>
#include <vector>

namespace {

struct RenderArgs {
  std::string mesh, paths, frame, out, svg;
  bool force = false, quiet = false;
  sw::cli::WeldOption weld;
  sw::cli::PictureFlags flags;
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
                   "default: the whole object, seen from its centre");
      a.add_option("-o,--output", o->out,
                   "output image; the format follows the extension: .png, .jpg or .jpeg")
          ->required();
      sw::cli::add_force_flag(a, o->force, "OUT");
      sw::cli::add_weld_option(a, o->weld);
      a.add_flag("-q,--quiet", o->quiet, "print nothing on success");
      a.add_option("--svg", o->svg,
                   "also write the paths as SVG polylines, projected as in the image");
      o->flags.add(a);
      return [o]() -> int {
        const sw::render::PictureOptions opts = o->flags.options();
        sw::render::check_image_path(o->out, o->force);  // before any time is spent
        if (!o->svg.empty()) {
          sw::render::check_svg_path(o->svg, o->force);
          if (o->paths.empty())
            throw sw::ArgumentError(fmt::format("{}: --svg draws the paths; give --paths", o->svg));
        }
        if (opts.transparent && sw::render::image_format(o->out) != sw::render::ImageFormat::kPng)
          throw sw::ArgumentError(
              fmt::format("{}: --transparent needs a .png (JPEG has no alpha channel)", o->out));
        sw::OpenOptions oo;
        oo.build = sw::cli::build_options(o->weld);
        sw::SimplicialComplex mesh = sw::open_mesh(o->mesh, oo);
        // Paths and frames walked on another mesh are refused before anything is drawn.
        if (!o->paths.empty()) sw::walk::check_walked_on(o->paths, "paths", mesh, o->mesh);
        if (!o->frame.empty()) sw::walk::check_walked_on(o->frame, "a frame", mesh, o->mesh);
        std::optional<sw::ViewFrame> frame;
        sw::Index frame_face = -1;
        if (!o->frame.empty()) {
          frame = sw::render::read_frame_json(o->frame, frame_face);
          if (frame->dimension() != mesh.ambient_dimension())
            throw sw::ArgumentError(fmt::format("{}: frame is {}x{} but the mesh lives in R^{}",
                                                o->frame, frame->dimension(), frame->dimension(),
                                                mesh.ambient_dimension()));
        }
        std::vector<sw::render::Polyline> paths;
        if (!o->paths.empty()) {
          paths = sw::render::read_paths_json(o->paths);
          sw::render::check_picture_paths(paths, mesh.ambient_dimension(), o->paths);
        }
        auto ctx = sw::render::make_headless_context();
        const sw::render::PictureResult pic = sw::render::render_picture(
            mesh, o->mesh, opts, frame ? &*frame : nullptr, frame_face, paths, !o->svg.empty());
        sw::render::write_image(o->out, pic.image, o->force);
        if (!o->svg.empty()) sw::render::write_svg(o->svg, pic.svg, o->force);
        if (!o->quiet)
          std::printf("wrote %s%s%s (%dx%d, %s)\n", o->out.c_str(), o->svg.empty() ? "" : " and ",
                      o->svg.c_str(), opts.width, opts.height, ctx->description().c_str());
        return 0;
      };
    }));

}  // namespace
