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
Viewer::FramePoint Viewer::frame_point(double x, double y) const {
  int fw, fh, ww, wh;
  win->framebuffer_size(fw, fh);
  glfwGetWindowSize(win->handle(), &ww, &wh);
  FramePoint p;
  p.x = x * double(fw) / std::max(ww, 1);
  p.y = fh - y * double(fh) / std::max(wh, 1);
  viewports(fw, fh, p.main, p.inset);
  return p;
}
bool Viewer::in_inset(double x, double y) const {
  if (!session->settings.inset) return false;
  const FramePoint p = frame_point(x, y);
  const render::Viewport& in = p.inset;
  return p.x >= in.x && p.x < in.x + in.width && p.y >= in.y && p.y < in.y + in.height;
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
