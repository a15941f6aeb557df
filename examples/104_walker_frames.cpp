// 104: drive the interactive walker step by step (what the viewer does with the mouse) and
// render what it sees: the face under the walker stays maximally projected at the centre.
//   104_walker_frames [MESH] [--out DIR] [--force]    writes DIR/104_walker_0.png ... _3.png
#include "example_support.hpp"

#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/walk/walker.hpp>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) try {
  const example::Args args =
      example::parse_args(argc, argv, "Drive the walker and draw what it sees", "torus", true);
  const sw::SimplicialComplex mesh = sw::open_mesh(args.mesh);
  const int n = mesh.ambient_dimension();
  const sw::walk::WalkMesh wm(mesh);
  sw::walk::Walker walker(wm, {0, sw::Vec3(0.3, 0.3, 0.4)}, sw::Vec2(1, 0));

  auto ctx = sw::render::make_headless_context();
  sw::render::Renderer r;
  r.set_mesh(mesh);
  sw::render::Polyline trail;  // where the walker has been
  trail.dimension = n;
  trail.color = sw::render::family_color(0);
  const auto keep = [&] {
    const sw::Vec p = walker.point();
    trail.points.insert(trail.points.end(), p.data(), p.data() + n);
  };
  keep();
  const sw::Vec2 drag(0.05, 0.02);  // one mouse move: right and a little up on screen
  for (int frame = 0; frame < 4; ++frame) {
    for (int k = 0; k < 25; ++k) {
      walker.step(drag);
      keep();
    }
    r.set_paths({trail});
    sw::render::SceneState s;
    s.frame = walker.frame();
    s.face = walker.position().face;
    // The sign of a facet's normal is arbitrary: in R^3 look at the surface from outside, as
    // `spacewalk render` and the Python module's render do.
    if (n == 3 && s.frame.rotation.row(2).dot(r.center() - s.frame.origin) < 0) {
      s.frame.rotation.row(1) *= -1;
      s.frame.rotation.row(2) *= -1;
    }
    sw::render::DrawOptions d;
    sw::render::ViewOptions v;
    r.fit_view(s, v, d, 640, 480);  // the whole surface around the walker
    const auto png = args.out / ("104_walker_" + std::to_string(frame) + ".png");
    sw::render::write_png(png, r.render_image(s, v, d, 640, 480), args.force);
    std::printf("step %3d: face %d, walked %.2f -> %s\n", 25 * (frame + 1), s.face,
                walker.stats().walked, png.lexically_normal().c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "104_walker_frames: %s\n", e.what());
  return 1;
}
