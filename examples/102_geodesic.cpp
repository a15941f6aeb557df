// 102: trace one straightest geodesic on the torus and draw it (headless, EGL).
//   102_geodesic [OUT_DIR] [--force]    writes OUT_DIR/102_geodesic.png
#include "example_support.hpp"

#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/walk/trace.hpp>

#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) try {
  const example::Args args = example::parse_args(argc, argv);
  const sw::SimplicialComplex torus = sw::open_mesh("torus");
  const sw::walk::WalkMesh wm(torus);
  sw::walk::TraceOptions opt;
  opt.length = 40;
  // Start in triangle 0, heading 30° from its first edge.
  const sw::walk::TraceResult t = sw::walk::trace_geodesic(
      wm, {0, sw::Vec3(0.3, 0.3, 0.4)},
      sw::walk::WalkMesh::direction_at_angle(30 * 3.141592653589793 / 180), opt);
  std::printf("walked %.3f, %lld edges crossed, stopped: %s\n", t.length, t.crossings,
              sw::walk::to_string(t.stopped));

  auto ctx = sw::render::make_headless_context();
  sw::render::Renderer r;
  r.set_mesh(torus);
  sw::render::Polyline line;
  line.dimension = 3;
  line.points.assign(t.path.points.data(), t.path.points.data() + t.path.size() * 3);
  r.set_paths({line});
  sw::render::SceneState s;
  s.frame = sw::ViewFrame::identity(3);  // tilted 55° about the screen's x axis
  s.frame.rotation << 1, 0, 0, 0, std::cos(0.96), -std::sin(0.96), 0, std::sin(0.96),
      std::cos(0.96);
  s.frame.origin = r.center();
  sw::render::DrawOptions d;
  d.marker = false;
  d.tubes = true;
  const auto png = args.out / "102_geodesic.png";
  sw::render::write_png(png, r.render_image(s, {}, d, 800, 600), args.force);
  std::printf("wrote %s\n", png.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "102_geodesic: %s\n", e.what());
  return 1;
}
