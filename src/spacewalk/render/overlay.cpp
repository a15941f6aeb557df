// The renderer's 2D overlay: rectangles and text (detail/overlay.hpp).
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/overlay.hpp>
#include <spacewalk/render/detail/shaders.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include <cstdio>
#include <cstdlib>

namespace sw::render::detail {

Overlay::Overlay() {
  prog_ = link_program(glsl::kOverlayProgram);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 32, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 32, reinterpret_cast<void*>(8));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 32, reinterpret_cast<void*>(24));
  glBindVertexArray(0);
}

Overlay::~Overlay() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
  if (glyph_tex_) glDeleteTextures(1, &glyph_tex_);
  glDeleteProgram(prog_);
}

void Overlay::rect(float x, float y, float w, float h, const Rgba& c) {
  const float q[6][2] = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y}, {x + w, y + h}, {x, y + h}};
  for (auto& p : q) verts_.insert(verts_.end(), {p[0], p[1], c[0], c[1], c[2], c[3], -1.0f, 0.0f});
}

bool Overlay::ensure_font() {
  if (!font_tried_) {
    font_tried_ = true;
    const char* env = std::getenv("SPACEWALK_FONT");
    const std::string path = env && *env ? env : kDefaultFontPath;
    if (font_.load(path)) {
      glGenTextures(1, &glyph_tex_);
      glBindTexture(GL_TEXTURE_2D, glyph_tex_);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, GlyphAtlas::kSide, GlyphAtlas::kSide, 0, GL_RED,
                   GL_UNSIGNED_BYTE, font_.pixels().data());
      glGenerateMipmap(GL_TEXTURE_2D);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glBindTexture(GL_TEXTURE_2D, 0);
    } else {
      static bool warned = false;  // once per process, however many renderers
      if (!warned)
        std::fprintf(stderr, "spacewalk: warning: %s; text uses the built-in bitmap font\n",
                     font_.error().c_str());
      warned = true;
    }
  }
  return font_.ok();
}

float Overlay::text_width(const std::string& text, float scale) {
  if (ensure_font()) return font_.width(text, 13.0f * scale);
  return float(stb_easy_font_width(const_cast<char*>(text.c_str()))) * scale;
}

void Overlay::text(float x, float y, const std::string& text, const Rgba& c, float scale) {
  auto& o = verts_;
  if (ensure_font()) {
    for (const GlyphQuad& g : font_.layout(text, x, y, 13.0f * scale)) {
      const float q[6][4] = {{g.x0, g.y0, g.u0, g.v0}, {g.x1, g.y0, g.u1, g.v0},
                             {g.x1, g.y1, g.u1, g.v1}, {g.x0, g.y0, g.u0, g.v0},
                             {g.x1, g.y1, g.u1, g.v1}, {g.x0, g.y1, g.u0, g.v1}};
      for (auto& p : q) o.insert(o.end(), {p[0], p[1], c[0], c[1], c[2], c[3], p[2], p[3]});
    }
    return;
  }
  // stb_easy_font emits quads (4 vertices of x, y, z, rgba8) at unit scale, ~7 px per line.
  static thread_local std::vector<char> buf(1 << 16);
  std::string t = text;
  for (char& ch : t)  // the font covers printable ASCII only
    if (ch != '\n' && (ch < 32 || ch > 126)) ch = '?';
  const int quads = stb_easy_font_print(0, 0, t.data(), nullptr, buf.data(), int(buf.size()));
  const float* f = reinterpret_cast<const float*>(buf.data());
  for (int q = 0; q < quads; ++q) {
    float px[4], py[4];
    for (int k = 0; k < 4; ++k) {
      px[k] = x + f[(q * 4 + k) * 4 + 0] * scale;
      py[k] = y + f[(q * 4 + k) * 4 + 1] * scale;
    }
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (int k : order) o.insert(o.end(), {px[k], py[k], c[0], c[1], c[2], c[3], -1.0f, 0.0f});
  }
}

void Overlay::flush(const Viewport& vp) {
  if (verts_.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glUseProgram(prog_);
  glUniform2f(glGetUniformLocation(prog_, "uViewportSize"), float(vp.width), float(vp.height));
  glUniform1i(glGetUniformLocation(prog_, "uGlyphs"), 1);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, glyph_tex_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(verts_.size() * sizeof(float)), verts_.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(verts_.size() / 8));
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  verts_.clear();
}

}  // namespace sw::render::detail
