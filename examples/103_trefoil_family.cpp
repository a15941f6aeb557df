// 103: a fan of geodesics on Artin's spun trefoil, a knotted 2-sphere in R^4 (paper Fig. 9),
// surface and paths coloured by 4D depth w (blue near, red far).
//   103_trefoil_family [OUT_DIR] [--force]    writes OUT_DIR/103_trefoil_family.png
#include "example_support.hpp"

#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/trace.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) try {
  const example::Args args = example::parse_args(argc, argv);
  const sw::SimplicialComplex knot = sw::open_mesh("spun-trefoil");
  auto ctx = sw::render::make_headless_context();
  sw::render::Renderer r;
  r.set_mesh(knot);

  // Five geodesics over 150° from the point nearest centre + radius·(0, 0, 0.5, 0.1).
  const sw::walk::WalkMesh wm(knot);
  const sw::Vec4 offset(0, 0, 0.5, 0.1);
  const sw::walk::SurfacePoint start = sw::walk::surface_point(
      sw::walk::locate(wm.mesh(), r.center() + r.radius() * sw::Vec(offset)));
  const sw::Vec2 dir = wm.project(start.face, sw::Vec(sw::Vec4(1, 0, 0, 0))).normalized();
  sw::walk::FamilyOptions fo;
  fo.count = 5;
  fo.spread_deg = 150;
  fo.trace.length = 3 * r.radius();
  const sw::walk::FamilyResult fam = sw::walk::trace_family(wm, start, dir, fo);
  std::printf("%zu geodesics, %lld edges crossed\n", fam.paths.size(), fam.crossings);

  std::vector<sw::render::Polyline> lines;
  for (const auto& p : fam.paths) {
    sw::render::Polyline l;
    l.dimension = 4;
    l.points.assign(p.path.points.data(), p.path.points.data() + p.path.size() * 4);
    l.color = sw::render::family_color(lines.size());
    lines.push_back(std::move(l));
  }
  r.set_paths(lines);
  // Screen x = a, y = c cos θ, gaze = b; the hidden w = c sin θ is the depth colour.
  sw::render::SceneState s;
  s.frame.rotation = sw::Mat::Zero(4, 4);
  s.frame.rotation(0, 0) = s.frame.rotation(1, 2) = s.frame.rotation(2, 1) = 1;
  s.frame.rotation(3, 3) = 1;
  s.frame.origin = r.center();
  sw::render::DrawOptions d;
  d.depth_color = true;
  d.paths_depth_color = true;
  d.tubes = true;
  d.marker = false;
  d.opacity = 0.7f;
  const auto png = args.out / "103_trefoil_family.png";
  sw::render::write_png(png, r.render_image(s, {}, d, 900, 700), args.force);
  std::printf("wrote %s\n", png.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "103_trefoil_family: %s\n", e.what());
  return 1;
}
