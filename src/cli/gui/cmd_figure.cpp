// `spacewalk figure 8a|8b|9a|9b|10a|10b|all -o OUT`: the paper's Figures 8–10 (§6), rendered
// headless: families of geodesics traced by the walker, drawn with and without the surface,
// coloured by 4D depth for the surfaces in R^4.
#include "../command.hpp"
#include "render_options.hpp"

#include <spacewalk/app/session.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using sw::Mat;
using sw::Vec;

struct Figure {
  const char* id;
  const char* caption;
  std::string mesh;
  bool surface;               ///< panel a (surface) or b (paths alone)
  bool depth;                 ///< 4D depth colour
  std::vector<double> start;  ///< start near centre + radius * start (ambient)
  std::vector<double> aim;    ///< initial heading (ambient direction)
  bool fan;
  int count;
  double spread_or_spacing;  ///< degrees (fan) or object radii (parallel)
  double length;             ///< object radii
  Mat rotation;              ///< view frame rows
  sw::Mat3 turn;             ///< 3D tilt of the projection volume
  double eye4 = 4.0;
  float opacity = 1.0f;
};

sw::Mat3 tilt(double about_x_deg, double about_y_deg) {
  return (Eigen::AngleAxisd(about_y_deg * M_PI / 180, sw::Vec3::UnitY()) *
          Eigen::AngleAxisd(about_x_deg * M_PI / 180, sw::Vec3::UnitX()))
      .toRotationMatrix();
}

using sw::render::projective_frame;

std::vector<Figure> figures() {
  std::vector<Figure> f;
  // Figure 8: a fan of geodesics from the outer equator of the ordinary torus in R^3.
  Figure t{"8a",
           "Figure 8a: geodesic family on the torus",
           "torus",
           true,
           false,
           {1, 0, 0},
           {0, 0.35, 1},
           true,
           9,
           120.0,
           9.0,
           Mat::Identity(3, 3),
           tilt(-58, 0)};
  f.push_back(t);
  t.id = "8b", t.caption = "Figure 8b: the same paths, surface removed", t.surface = false;
  f.push_back(t);
  // Figure 9: selected geodesics on the spun trefoil knotted sphere in R^4, projected to R^3
  // (screen x = a, screen y = c cos θ, gaze = b: the knotted arc's "curtain", seen from a
  // little above; the hidden w = c sin θ is the 4D depth colour, and the 4D perspective
  // swells the near half so the curtain opens into the sphere it comes from).
  Mat spun = Mat::Zero(4, 4);
  spun(0, 0) = 1, spun(1, 2) = 1, spun(2, 1) = 1, spun(3, 3) = 1;
  Figure s{"9a",
           "Figure 9a: geodesics on the spun trefoil (4D depth: blue near, red far)",
           "spun-trefoil",
           true,
           true,
           {0.0, 0.0, 0.5, 0.1},
           {1, 0, 0, 0},
           true,
           5,
           150.0,
           6.0,
           spun,
           tilt(-25, 20),
           2.5,
           0.8f};
  f.push_back(s);
  s.id = "9b", s.caption = "Figure 9b: the same paths without the surface", s.surface = false;
  f.push_back(s);
  // Figure 10: a parallel family on the projective plane in R^4, projected part way between
  // Steiner's Roman surface (α = 0) and the cross-cap (α = π/2).
  Figure p{"10a",
           "Figure 10a: geodesic family on the projective plane (alpha = pi/4)",
           "projective-plane",
           true,
           true,
           {0.3, 0.3, 0.3, 0.3},
           {0, 0, 1, 0},
           false,
           9,
           0.04,
           4.0,
           projective_frame(M_PI / 4),
           tilt(-25, 30),
           3.0,
           0.55f};
  f.push_back(p);
  p.id = "10b", p.caption = "Figure 10b: the same paths without the surface", p.surface = false;
  f.push_back(p);
  return f;
}

/// What the user changed of a figure (unset = the paper's choice).
struct FigureOverrides {
  int count = 0;              ///< family size (0 = the figure's)
  double length = 0;          ///< object radii (0 = the figure's)
  std::vector<double> start;  ///< offset from the centre in object radii (empty = the figure's)
  sw::cli::PictureFlags look;
};

sw::render::Image render_figure(Figure fig, const FigureOverrides& ov,
                                const sw::render::PictureOptions& look, int w, int h) {
  if (ov.count > 0) fig.count = ov.count;
  if (ov.length > 0) fig.length = ov.length;
  if (!ov.start.empty()) {
    if (ov.start.size() != fig.start.size())
      throw sw::ArgumentError(fmt::format("--start: figure {} lives in R^{}, give {} numbers",
                                          fig.id, fig.start.size(), fig.start.size()));
    fig.start = ov.start;
  }
  sw::app::Session s(fig.mesh);
  const auto& m = s.mesh();
  const int n = m.ambient_dimension();
  sw::render::Renderer r;
  r.set_mesh(m);
  Vec start = r.center() + r.radius() * Eigen::Map<const Vec>(fig.start.data(), n);
  s.place_near(start);
  s.aim(Eigen::Map<const Vec>(fig.aim.data(), n));
  s.set_family(fig.fan, fig.count,
               fig.fan ? fig.spread_or_spacing : fig.spread_or_spacing * r.radius(),
               fig.length * r.radius());
  r.set_paths(s.family_paths());
  sw::render::SceneState sc;
  sc.frame.rotation = fig.rotation;
  sc.frame.origin = r.center();
  sw::render::apply_look_frame(look, sc.frame, fig.mesh, false);
  sc.face = -1;
  sc.marker_at_origin = false;
  sc.marker_point = s.walking_scene().frame.origin;  // the walker: where the family starts
  sw::render::ViewOptions v;
  v.turn = fig.turn;
  if (!look.turn.empty()) v.turn = sw::render::parse_turn(look.turn);
  v.eye4d = fig.eye4;
  sw::render::DrawOptions d;
  d.surface = fig.surface;
  d.depth_color = fig.depth && fig.surface;
  d.paths_depth_color = fig.depth && !fig.surface;
  d.opacity = fig.opacity;
  d.tubes = true;
  d.tube_px = 4.0f;  // at 768 px, in proportion to the image both ways (thin on small ones)
  d.line_px = d.tube_px;
  d.px_scale = std::max(0.5f, float(std::min(w, h)) / 768.0f);
  d.shading = sw::render::Shading::kSmooth;
  d.title = fig.caption;
  d.highlight_face = false;
  sw::render::apply_look_draw(look, d);
  r.fit_view(sc, v, d, w, h);  // colour bar: the w range of the surface and paths drawn
  return r.render_image(sc, v, d, w, h);
}

struct FigureArgs {
  std::string which, out, size = "1200x900";
  bool force = false, quiet = false;
  FigureOverrides ov;
};

SW_COMMAND("figure", "Reproduce the paper's Figures 8-10 as PNGs (headless)", 61, ([](CLI::App& a) {
             auto o = std::make_shared<FigureArgs>();
             a.add_option("figure", o->which, "8a, 8b, 9a, 9b, 10a, 10b or all")
                 ->required()
                 ->check(CLI::IsMember({"8a", "8b", "9a", "9b", "10a", "10b", "all"}));
             a.add_option("-o,--output", o->out,
                          "output image, .png or .jpg (a folder for 'all', created if missing)")
                 ->required();
             a.add_option("--size", o->size, "image size WxH (each side up to 8192)")
                 ->capture_default_str();
             a.add_option("--count", o->ov.count, "number of geodesics in the family")
                 ->check(CLI::Range(1, 200));
             a.add_option("--length", o->ov.length, "length of each geodesic, in object radii")
                 ->check(CLI::Range(0.001, 1000.0));
             a.add_option("--start", o->ov.start,
                          "start near centre + radius * (these N numbers), e.g. --start 1 0 0");
             o->ov.look.add(a, true);
             sw::cli::add_force_flag(a, o->force, "image");
             a.add_flag("-q,--quiet", o->quiet, "print nothing on success");
             return [o]() -> int {
               int w = 0, h = 0;
               sw::render::parse_size(o->size, w, h);
               sw::render::PictureOptions look = o->ov.look.options();
               look.xray = false;  // paths behind the surface stay hidden, as in the paper
               std::vector<std::pair<Figure, fs::path>> jobs;
               for (auto& f : figures()) {
                 if (o->which == "all")
                   jobs.push_back({f, fs::path(o->out) / fmt::format("figure-{}.png", f.id)});
                 else if (o->which == f.id)
                   jobs.push_back({f, fs::path(o->out)});
               }
               if (o->which == "all") {
                 std::error_code ec;
                 if (fs::exists(o->out, ec) && !fs::is_directory(o->out, ec))
                   throw sw::IoError(
                       fmt::format("{}: is a file; with 'all', -o names a folder", o->out));
                 fs::create_directories(o->out, ec);
                 if (!fs::is_directory(o->out))
                   throw sw::IoError(
                       fmt::format("{}: cannot create the folder: {}", o->out, ec.message()));
               }
               for (auto& [f, p] : jobs) {  // refuse before spending any time rendering
                 sw::render::check_image_path(p, o->force);
                 if (look.transparent &&
                     sw::render::image_format(p) != sw::render::ImageFormat::kPng)
                   throw sw::ArgumentError(fmt::format(
                       "{}: --transparent needs a .png (JPEG has no alpha channel)", p.string()));
               }
               auto ctx = sw::render::make_headless_context();
               for (auto& [f, p] : jobs) {
                 sw::render::write_image(p, render_figure(f, o->ov, look, w, h), o->force);
                 if (!o->quiet) std::printf("wrote %s (%s)\n", p.c_str(), f.caption);
               }
               return 0;
             };
           }));

}  // namespace
