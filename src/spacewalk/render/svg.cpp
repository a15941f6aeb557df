// The paths as SVG polylines, projected as in the image (renderer.hpp, paths_svg).
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sw::render {

std::string Renderer::paths_svg(const SceneState& s, const ViewOptions& v, const DrawOptions& d,
                                int width, int height) const {
  width = std::max(width, 1), height = std::max(height, 1);
  const Camera cam = make_camera(v, radius_, double(width) / height);
  const float ps =
      d.px_scale > 0 ? d.px_scale : std::max(1.0f, float(std::min(width, height)) / 768.0f);
  const float stroke = (d.tubes ? d.tube_px : d.line_px) * ps;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">\n"
      "<clipPath id=\"image\"><rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\"/></clipPath>\n"
      "<g clip-path=\"url(#image)\" fill=\"none\" stroke-width=\"{2:.3g}\" "
      "stroke-linecap=\"round\" stroke-linejoin=\"round\">\n",
      width, height, stroke);
  const auto& f = s.frame;
  int index = 0;
  for (const Polyline& l : impl_->path_lines) {
    const int i = index++;
    if (l.dimension != f.dimension() || l.size() < 2) continue;
    auto c8 = [&](int k) { return int(std::lround(std::clamp(l.color[k], 0.0f, 1.0f) * 255)); };
    const std::string head = fmt::format(
        "<polyline data-path=\"{}\" stroke=\"rgb({},{},{})\" stroke-opacity=\"{:.3g}\" points=\"",
        i, c8(0), c8(1), c8(2), std::clamp(l.color[3], 0.0f, 1.0f));
    std::string pts;
    int n = 0;
    auto flush = [&] {
      if (n >= 2) out += head + pts + "\"/>\n";
      pts.clear();
      n = 0;
    };
    for (size_t k = 0; k < l.size(); ++k) {
      Vec3 ndc;
      const Eigen::Map<const Vec> p(&l.points[k * size_t(l.dimension)], l.dimension);
      if (!project_to_ndc(f, cam, p, ndc) || !ndc.allFinite()) {  // behind the camera: break
        flush();
        continue;
      }
      // Far outside the image the clip path hides the line; bound the numbers written.
      const double x = std::clamp((ndc.x() + 1) * 0.5 * width, -10.0 * width, 11.0 * width),
                   y = std::clamp((1 - ndc.y()) * 0.5 * height, -10.0 * height, 11.0 * height);
      pts += fmt::format("{}{:.2f},{:.2f}", n ? " " : "", x, y);
      ++n;
    }
    flush();
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace sw::render
