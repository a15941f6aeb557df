// Glyph atlas through stb_truetype (libstb from Debian provides the implementation).
#include <spacewalk/render/detail/font.hpp>

#include <stb_truetype.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

namespace sw::render {

bool GlyphAtlas::load(const std::string& path) {
  pixels_.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error_ = fmt::format("{}: cannot open the font file", path);
    return false;
  }
  std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  if (ttf.size() < 12 ||
      !stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0))) {
    error_ = fmt::format("{}: not a TrueType font", path);
    return false;
  }
  int asc = 0, desc = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &asc, &desc, &gap);
  ascent_ = asc - desc > 0 ? float(asc) / float(asc - desc) : 0.8f;
  std::vector<std::uint8_t> px(size_t(kSide) * kSide, 0);
  stbtt_bakedchar baked[95];
  if (stbtt_BakeFontBitmap(ttf.data(), 0, kBakePx, px.data(), kSide, kSide, 32, 95, baked) == 0) {
    error_ = fmt::format("{}: glyphs do not fit the atlas", path);
    return false;
  }
  for (int i = 0; i < 95; ++i)
    chars_[size_t(i)] = {baked[i].x0,   baked[i].y0,   baked[i].x1,      baked[i].y1,
                         baked[i].xoff, baked[i].yoff, baked[i].xadvance};
  pixels_ = std::move(px);
  return true;
}

std::vector<GlyphQuad> GlyphAtlas::layout(const std::string& text, float x, float y,
                                          float px) const {
  std::vector<GlyphQuad> out;
  if (!ok()) return out;
  const float s = px / kBakePx, base = y + ascent_ * px;
  float pen = x, line = 0;
  for (char ch : text) {
    if (ch == '\n') {
      pen = x, line += 1.2f * px;
      continue;
    }
    const int i = (ch < 32 || ch > 126) ? '?' - 32 : ch - 32;
    const Baked& b = chars_[size_t(i)];
    const float inv = 1.0f / kSide;
    if (b.x1 > b.x0)
      out.push_back({pen + b.xoff * s, base + line + b.yoff * s, pen + (b.xoff + (b.x1 - b.x0)) * s,
                     base + line + (b.yoff + (b.y1 - b.y0)) * s, b.x0 * inv, b.y0 * inv, b.x1 * inv,
                     b.y1 * inv});
    pen += b.xadvance * s;
  }
  return out;
}

float GlyphAtlas::width(const std::string& text, float px) const {
  float w = 0, best = 0;
  for (char ch : text) {
    if (ch == '\n') {
      best = std::max(best, w), w = 0;
      continue;
    }
    const int i = (ch < 32 || ch > 126) ? '?' - 32 : ch - 32;
    w += chars_[size_t(i)].xadvance * px / kBakePx;
  }
  return std::max(best, w);
}

}  // namespace sw::render
