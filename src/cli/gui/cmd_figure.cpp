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
  double distance = 2.7;  ///< camera distance, object radii
};

sw::Mat3 tilt(double about_x_deg, double about_y_deg) {
  return (Eigen::AngleAxisd(about_y_deg * M_PI / 180, sw::Vec3::UnitY()) *
          Eigen::AngleAxisd(about_x_deg * M_PI / 180, sw::Vec3::UnitX()))
      .toRotationMatrix();
}

// Projective plane (yz, xz, xy, x²−y²) seen through P_α = (yz, xy, cos α·xz + sin α·(x²−y²)):
// rows x = e0, y = e2, gaze = cos α e1 + sin α e3, hidden w = the orthogonal mix
// (shapes/projective.hpp).
Mat projective_frame(double alpha) {
  Mat r = Mat::Zero(4, 4);
  r(0, 0) = 1;
  r(1, 2) = 1;
  r(2, 1) = std::cos(alpha), r(2, 3) = std::sin(alpha);
  r(3, 1) = -std::sin(alpha), r(3, 3) = std::cos(alpha);
  return r;
}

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
           0.8f,
           3.3};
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

sw::render::Image render_figure(const Figure& fig, int w, int h) {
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
  sc.face = -1;
  sc.marker_at_origin = false;
  sc.marker_point = s.walking_scene().frame.origin;  // the walker: where the family starts
  sw::render::ViewOptions v;
  v.turn = fig.turn;
  v.eye4d = fig.eye4;
  v.distance = fig.distance;
  sw::render::DrawOptions d;
  d.surface = fig.surface;
  d.depth_color = fig.depth && fig.surface;
  d.paths_depth_color = fig.depth && !fig.surface;
  d.opacity = fig.opacity;
  d.tubes = true;
  d.tube_px = std::max(3.0f, h / 170.0f);
  d.line_px = d.tube_px;
  d.shading = sw::render::Shading::kSmooth;
  d.title = fig.caption;
  d.highlight_face = false;
  if (fig.depth && n >= 4) {  // colour bar spans the object's actual 4D depth in this view
    double lo = 1e300, hi = -1e300;
    for (sw::Index i = 0; i < m.num_vertices(); ++i) {
      const double w = fig.rotation.row(3).dot(m.position(i) - sc.frame.origin);
      lo = std::min(lo, w), hi = std::max(hi, w);
    }
    d.depth_lo = float(lo), d.depth_hi = float(hi);
  }
  return r.render_image(sc, v, d, w, h);
}

struct FigureArgs {
  std::string which, out, size = "1200x900";
  bool force = false, quiet = false;
};

SW_COMMAND("figure", "Reproduce the paper's Figures 8-10 as PNGs (headless)", 61, ([](CLI::App& a) {
             auto o = std::make_shared<FigureArgs>();
             a.add_option("figure", o->which, "8a, 8b, 9a, 9b, 10a, 10b or all")
                 ->required()
                 ->check(CLI::IsMember({"8a", "8b", "9a", "9b", "10a", "10b", "all"}));
             a.add_option("-o,--output", o->out,
                          "output PNG (a folder for 'all', created if missing)")
                 ->required();
             a.add_option("--size", o->size, "image size WxH")->capture_default_str();
             sw::cli::add_force_flag(a, o->force, "image");
             a.add_flag("-q,--quiet", o->quiet, "print nothing on success");
             return [o]() -> int {
               int w = 0, h = 0;
               sw::render::parse_size(o->size, w, h);
               std::vector<std::pair<Figure, fs::path>> jobs;
               for (auto& f : figures()) {
                 if (o->which == "all")
                   jobs.push_back({f, fs::path(o->out) / fmt::format("figure-{}.png", f.id)});
                 else if (o->which == f.id)
                   jobs.push_back({f, fs::path(o->out)});
               }
               if (o->which == "all") {
                 std::error_code ec;
                 fs::create_directories(o->out, ec);
                 if (!fs::is_directory(o->out))
                   throw sw::IoError(fmt::format("{}: cannot create the folder", o->out));
               }
               for (auto& [f, p] : jobs)  // refuse before spending any time rendering
                 if (!o->force && fs::exists(p))
                   throw sw::IoError(
                       fmt::format("{}: exists (use --force to overwrite)", p.string()));
               auto ctx = sw::render::make_headless_context();
               for (auto& [f, p] : jobs) {
                 sw::render::write_png(p, render_figure(f, w, h), o->force);
                 if (!o->quiet) std::printf("wrote %s (%s)\n", p.c_str(), f.caption);
               }
               return 0;
             };
           }));

}  // namespace
