// 102: trace one straightest geodesic on a surface and draw it (headless, EGL).
//   102_geodesic [MESH] [--out DIR] [--force]    writes DIR/102_geodesic.png (default torus)
#include "example_support.hpp"

#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/walk/trace.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

int main(int argc, char** argv) try {
  const example::Args args =
      example::parse_args(argc, argv, "Trace a geodesic on a surface and draw it", "torus", true);
  const sw::SimplicialComplex mesh = sw::open_mesh(args.mesh);
  const sw::walk::WalkMesh wm(mesh);
  sw::walk::TraceOptions opt;
  opt.length = 40;
  // Start in triangle 0, heading 30° from its first edge.
  const sw::walk::TraceResult t = sw::walk::trace_geodesic(
      wm, {0, sw::Vec3(0.3, 0.3, 0.4)},
      sw::walk::WalkMesh::direction_at_angle(30 * std::numbers::pi / 180), opt);
  std::printf("walked %.3f, %lld edges crossed, stopped: %s\n", t.length, t.crossings,
              sw::walk::to_string(t.stopped));
  std::printf("path: %zu points in R^%d\n", t.path.size(), t.dimension);

  // Seen from the centre of the bounding box, tilted 55° about the screen's x axis; the
  // camera distance is fitted so the whole surface is in the picture.
  const sw::TopologyInfo info = sw::compute_topology(mesh);
  const int n = mesh.ambient_dimension();
  sw::render::SceneState s;
  s.frame = sw::ViewFrame::identity(n);
  const double c = std::cos(0.96), sn = std::sin(0.96);
  s.frame.rotation.block(1, 1, 2, 2) << c, -sn, sn, c;
  s.frame.origin = 0.5 * (info.bbox_min + info.bbox_max);
  auto ctx = sw::render::make_headless_context();
  sw::render::Renderer r;
  r.set_mesh(mesh);
  sw::render::Polyline line;
  line.dimension = n;
  line.points.assign(t.path.points.data(), t.path.points.data() + t.path.size() * n);
  line.color = sw::render::family_color(0);
  r.set_paths({line});
  sw::render::DrawOptions d;
  d.marker = false;
  d.tubes = true;
  sw::render::ViewOptions v;
  r.fit_view(s, v, d, 800, 600);
  const auto png = args.out / "102_geodesic.png";
  sw::render::write_png(png, r.render_image(s, v, d, 800, 600), args.force);
  std::printf("wrote %s\n", png.lexically_normal().c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "102_geodesic: %s\n", e.what());
  return 1;
}
