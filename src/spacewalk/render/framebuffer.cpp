// Offscreen colour + depth target (framebuffer.hpp).
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/detail/gl.hpp>
#include <spacewalk/render/framebuffer.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace sw::render {

Framebuffer::Framebuffer(int width, int height, int samples)
    : w_(width), h_(height), samples_(samples) {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples_, 0, int(max_samples));
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, w_, h_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, w_, h_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error(
        fmt::format("offscreen framebuffer {}x{} ({} samples) is incomplete", w_, h_, samples_));
  glGenFramebuffers(1, &resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glGenRenderbuffers(1, &resolve_color_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w_, h_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

Framebuffer::~Framebuffer() {
  GLuint rbs[3] = {color_, depth_, resolve_color_};
  glDeleteRenderbuffers(3, rbs);
  GLuint fbs[2] = {fbo_, resolve_fbo_};
  glDeleteFramebuffers(2, fbs);
}

void Framebuffer::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w_, h_);
}

Image Framebuffer::read() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image img(w_, h_);
  std::vector<std::uint8_t> tmp(img.rgba.size());
  glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, tmp.data());
  const size_t row = size_t(w_) * 4;
  for (int y = 0; y < h_; ++y)  // GL rows start at the bottom
    std::memcpy(&img.rgba[size_t(y) * row], &tmp[size_t(h_ - 1 - y) * row], row);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  return img;
}

void Framebuffer::blit_to(unsigned target, int x, int y) {
  blit_to(target, x, y, w_, h_);
}

void Framebuffer::blit_to(unsigned target, int x, int y, int w, int h) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, w_, h_, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT,
                    w == w_ && h == h_ ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, target);
}

void Framebuffer::copy_rect_to(Framebuffer& target, int x, int y, int w, int h) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.fbo_);
  glDisable(GL_SCISSOR_TEST);  // the scissor clips blits too
  glBlitFramebuffer(x, y, x + w, y + h, x, y, x + w, y + h,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target.fbo_);
}

}  // namespace sw::render
