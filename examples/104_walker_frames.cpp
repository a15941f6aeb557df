// 104: drive the interactive walker step by step (what the viewer does with the mouse) and
// render what it sees: the face under the walker stays maximally projected at the centre.
//   104_walker_frames [OUT_DIR] [--force]    writes OUT_DIR/104_walker_0.png ... _3.png
#include "example_support.hpp"

#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/walk/walker.hpp>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) try {
  const example::Args args = example::parse_args(argc, argv);
  const sw::SimplicialComplex torus = sw::open_mesh("torus");
  const sw::walk::WalkMesh wm(torus);
  sw::walk::Walker walker(wm, {0, sw::Vec3(0.3, 0.3, 0.4)}, sw::Vec2(1, 0));

  auto ctx = sw::render::make_headless_context();
  sw::render::Renderer r;
  r.set_mesh(torus);
  sw::render::Polyline trail;  // where the walker has been
  trail.dimension = 3;
  const sw::Vec2 drag(0.05, 0.02);  // one mouse move: right and a little up on screen
  for (int frame = 0; frame < 4; ++frame) {
    for (int k = 0; k < 25; ++k) {
      const sw::Vec p = walker.point();
      trail.points.insert(trail.points.end(), p.data(), p.data() + 3);
      walker.step(drag);
    }
    r.set_trail(trail);
    sw::render::SceneState s;
    s.frame = walker.frame();
    s.face = walker.position().face;
    // The sign of a facet's normal is arbitrary: look at the torus from outside, as
    // `spacewalk render` does (the Python module's render does the same).
    if (s.frame.rotation.row(2).dot(r.center() - s.frame.origin) < 0) {
      s.frame.rotation.row(1) *= -1;
      s.frame.rotation.row(2) *= -1;
    }
    const auto png = args.out / ("104_walker_" + std::to_string(frame) + ".png");
    sw::render::write_png(png, r.render_image(s, {}, {}, 640, 480), args.force);
    std::printf("step %3d: face %d, walked %.2f -> %s\n", 25 * (frame + 1), s.face,
                walker.stats().walked, png.c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "104_walker_frames: %s\n", e.what());
  return 1;
}
