// 103: a fan of geodesics on Artin's spun trefoil, a knotted 2-sphere in R^4 (paper Fig. 9),
// surface and paths coloured by 4D depth w (blue near, red far).
//   103_trefoil_family [MESH] [--out DIR] [--force]    writes DIR/103_trefoil_family.png
#include "example_support.hpp"

#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/trace.hpp>

#include <cstdio>
#include <exception>
#include <vector>

int main(int argc, char** argv) try {
  const example::Args args = example::parse_args(
      argc, argv, "A fan of geodesics on a surface in R^4, coloured by 4D depth", "spun-trefoil",
      true);
  const sw::SimplicialComplex knot = sw::open_mesh(args.mesh);
  const int n = knot.ambient_dimension();
  const sw::TopologyInfo info = sw::compute_topology(knot);
  const sw::Vec centre = 0.5 * (info.bbox_min + info.bbox_max);
  const double radius = 0.5 * (info.bbox_max - info.bbox_min).norm();

  // Five geodesics over 150° from the point nearest centre + radius·(0, 0, 0.5, 0.1), the
  // middle one heading along the start triangle's first edge (angle 0).
  sw::Vec offset = sw::Vec::Zero(n);
  offset(2) = 0.5;
  if (n > 3) offset(3) = 0.1;
  const sw::walk::WalkMesh wm(knot);
  const sw::walk::SurfacePoint start =
      sw::walk::surface_point(sw::walk::locate(knot, centre + radius * offset));
  const sw::Vec2 dir = sw::walk::WalkMesh::direction_at_angle(0);
  sw::walk::FamilyOptions fo;
  fo.count = 5;
  fo.spread_deg = 150;
  fo.trace.length = 3 * radius;
  const sw::walk::FamilyResult fam = sw::walk::trace_family(wm, start, dir, fo);
  std::printf("%zu geodesics from face %d, %lld edges crossed\n", fam.paths.size(), start.face,
              fam.crossings);

  std::vector<sw::render::Polyline> lines;
  for (const auto& p : fam.paths) {
    sw::render::Polyline l;
    l.dimension = n;
    l.points.assign(p.path.points.data(), p.path.points.data() + p.path.size() * n);
    l.color = sw::render::family_color(lines.size());
    lines.push_back(std::move(l));
  }
  // Screen x = a, y = c cos θ, gaze = b; the hidden w = c sin θ is the depth colour.
  sw::render::SceneState s;
  s.frame = sw::ViewFrame::identity(n);
  s.frame.rotation.row(1).swap(s.frame.rotation.row(2));
  s.frame.origin = centre;
  auto ctx = sw::render::make_headless_context();
  sw::render::Renderer r;
  r.set_mesh(knot);
  r.set_paths(lines);
  sw::render::DrawOptions d;
  d.depth_color = true;
  d.paths_depth_color = true;
  d.tubes = true;
  d.marker = false;
  d.opacity = 0.7f;
  sw::render::ViewOptions v;
  r.fit_view(s, v, d, 900, 700);  // the whole knot, clear of the colour bar
  const auto png = args.out / "103_trefoil_family.png";
  sw::render::write_png(png, r.render_image(s, v, d, 900, 700), args.force);
  std::printf("wrote %s\n", png.lexically_normal().c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "103_trefoil_family: %s\n", e.what());
  return 1;
}
