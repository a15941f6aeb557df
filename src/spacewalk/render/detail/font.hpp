#pragma once
/// \file font.hpp
/// Text for titles and labels from a TrueType font (DejaVu Sans from fonts-dejavu-core) baked
/// once into a glyph atlas with stb_truetype. Internal to render/: the renderer uploads the
/// atlas as a texture and draws each glyph as a textured quad.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sw::render {

/// One glyph quad: pixel rectangle (origin top-left, y down) and atlas coordinates.
struct GlyphQuad {
  float x0, y0, x1, y1;
  float u0, v0, u1, v1;
};

/// Printable ASCII (32..126) baked at a fixed pixel height; other bytes print as '?'.
class GlyphAtlas {
 public:
  /// Pixel height the glyphs are baked at; drawn larger or smaller with mipmapped filtering.
  static constexpr float kBakePx = 64.0f;
  static constexpr int kSide = 1024;  ///< atlas width and height (one byte per texel)

  /// Load and bake `path`. \return false (atlas unusable, reason in error()) when the file
  /// cannot be read or is not a TrueType font
  bool load(const std::string& path);
  bool ok() const { return !pixels_.empty(); }
  const std::string& error() const { return error_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }

  /// Quads of `text` whose line of height `px` pixels has its top at (x, y).
  std::vector<GlyphQuad> layout(const std::string& text, float x, float y, float px) const;
  /// Width in pixels of `text` at height `px`.
  float width(const std::string& text, float px) const;

 private:
  struct Baked {
    std::uint16_t x0, y0, x1, y1;
    float xoff, yoff, xadvance;
  };
  std::array<Baked, 95> chars_{};
  std::vector<std::uint8_t> pixels_;
  float ascent_ = 0.8f;  ///< fraction of kBakePx above the baseline
  std::string error_;
};

}  // namespace sw::render
