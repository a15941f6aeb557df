// Depth and path-index colours (colormap.hpp).
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/colormap.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace sw::render {

Rgba depth_colormap(double t, ColorMap m) {
  t = std::clamp(t, 0.0, 1.0);
  // The same control points as glsl::kColormap (piecewise linear in five stops).
  static const float kCool[5][3] = {{0.230f, 0.299f, 0.754f},
                                    {0.552f, 0.690f, 0.996f},
                                    {0.866f, 0.866f, 0.866f},
                                    {0.957f, 0.604f, 0.482f},
                                    {0.706f, 0.016f, 0.150f}};
  static const float kViridis[5][3] = {{0.267f, 0.005f, 0.329f},
                                       {0.229f, 0.322f, 0.546f},
                                       {0.128f, 0.567f, 0.551f},
                                       {0.369f, 0.789f, 0.383f},
                                       {0.993f, 0.906f, 0.144f}};
  if (m == ColorMap::kBlueWhiteRed) {
    const float a = float(t < 0.5 ? 2 * t : 2 * t - 1);
    if (t < 0.5) return {0.1f + 0.9f * a, 0.2f + 0.8f * a, 1.0f, 1.0f};
    return {1.0f, 1.0f - 0.9f * a, 1.0f - 0.9f * a, 1.0f};
  }
  const auto& c = m == ColorMap::kViridis ? kViridis : kCool;
  const double s = t * 4;
  const int i = std::min(3, int(s));
  const float f = float(s - i);
  return {c[i][0] + (c[i + 1][0] - c[i][0]) * f, c[i][1] + (c[i + 1][1] - c[i][1]) * f,
          c[i][2] + (c[i + 1][2] - c[i][2]) * f, 1.0f};
}

Rgba path_index_color(size_t i, size_t n) {
  return depth_colormap(n > 1 ? 0.85 * double(i) / double(n - 1) : 0.0, ColorMap::kViridis);
}

ColorMap parse_colormap(const std::string& name) {
  if (name == "coolwarm") return ColorMap::kCoolwarm;
  if (name == "viridis") return ColorMap::kViridis;
  if (name == "bwr") return ColorMap::kBlueWhiteRed;
  throw ArgumentError(
      fmt::format("colour map '{}': expected coolwarm (default), viridis or bwr", name));
}

}  // namespace sw::render
