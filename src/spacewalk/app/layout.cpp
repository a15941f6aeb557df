// Where the views sit in the window (viewer_app.hpp): the walking view, the inset, and the
// scale of a pixel at the interest point.
#include <spacewalk/app/detail/viewer_app.hpp>

#include <algorithm>
#include <cmath>

namespace sw::app {

void Viewer::viewports(int fw, int fh, render::Viewport& main, render::Viewport& inset) const {
  main = {0, 0, fw, fh};
  const int iw = std::max(120, fw * 3 / 10), ih = std::max(90, fh * 3 / 10);
  inset = {fw - iw - 10, 10, iw, ih};
}
bool Viewer::in_inset(double x, double y) const {
  if (!session->settings.inset) return false;
  int fw, fh, ww, wh;
  win->framebuffer_size(fw, fh);
  glfwGetWindowSize(win->handle(), &ww, &wh);
  const double sx = double(fw) / std::max(ww, 1), sy = double(fh) / std::max(wh, 1);
  render::Viewport m, in;
  viewports(fw, fh, m, in);
  const double px = x * sx, py = fh - y * sy;  // GL coordinates
  return px >= in.x && px < in.x + in.width && py >= in.y && py < in.y + in.height;
}
/// Mesh units per pixel at the interest point in the walking view.
double Viewer::units_per_pixel() const {
  int fw, fh;
  win->framebuffer_size(fw, fh);
  auto v = session->walking_view();
  return 2.0 * v.distance * renderer->radius() * std::tan(v.fov_deg * M_PI / 360.0) /
         std::max(fh, 1);
}

}  // namespace sw::app
