#pragma once
/// \file overlay.hpp
/// The renderer's 2D overlay: solid rectangles and text in pixel coordinates (origin at the
/// top left of the viewport), collected during a frame and drawn in one call. Text is DejaVu
/// Sans (kDefaultFontPath or $SPACEWALK_FONT) about 13·scale pixels high; without the font
/// file a bitmap font (stb_easy_font), after one warning on stderr.
#include <spacewalk/render/detail/font.hpp>
#include <spacewalk/render/detail/gl.hpp>
#include <spacewalk/render/renderer.hpp>

#include <string>
#include <vector>

namespace sw::render::detail {

class Overlay {
 public:
  /// \pre a current GL context
  Overlay();
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  void rect(float x, float y, float w, float h, const Rgba& c);
  void text(float x, float y, const std::string& text, const Rgba& c, float scale = 1.0f);
  /// Width in pixels of text(…, text, …, scale).
  float text_width(const std::string& text, float scale = 1.0f);
  /// Draw what was collected into viewport `vp` (blended, no depth test) and start afresh.
  void flush(const Viewport& vp);

 private:
  bool ensure_font();

  GLuint prog_ = 0, vao_ = 0, vbo_ = 0;
  std::vector<float> verts_;  // x, y, r, g, b, a, u, v per vertex; u < 0 = solid
  // the glyph atlas, loaded on first use; the bitmap font when it cannot be
  GlyphAtlas font_;
  GLuint glyph_tex_ = 0;
  bool font_tried_ = false;
};

}  // namespace sw::render::detail
