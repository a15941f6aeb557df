// Uses the installed GUI component: one headless image of a sphere through EGL.
#include <spacewalk/open.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/renderer.hpp>

#include <cstdio>

int main() {
  const sw::SimplicialComplex mesh = sw::open_mesh("sphere");
  auto ctx = sw::render::make_headless_context();
  sw::render::Renderer r;
  r.set_mesh(mesh);
  sw::render::SceneState s;
  s.frame = sw::ViewFrame::identity(3);
  s.frame.origin = r.center();
  const sw::render::Image img = r.render_image(s, {}, {}, 32, 32);
  const std::uint8_t* centre = img.pixel(16, 16);
  std::printf("rendered %dx%d, centre %d %d %d\n", img.width, img.height, centre[0], centre[1],
              centre[2]);
  // The sphere covers the centre: not the white background.
  return centre[0] < 250 || centre[1] < 250 || centre[2] < 250 ? 0 : 1;
}
