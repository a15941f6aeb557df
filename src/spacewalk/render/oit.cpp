// Weighted blended order-independent transparency (detail/oit.hpp).
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/oit.hpp>
#include <spacewalk/render/detail/shaders.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace sw::render::detail {

WeightedOit::WeightedOit() {
  prog_ = link_program(glsl::kOitProgram);
  glGenVertexArrays(1, &vao_);
}

WeightedOit::~WeightedOit() {
  GLuint texs[] = {accum_, weight_};
  if (fbo_) glDeleteTextures(2, texs), glDeleteFramebuffers(1, &fbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(prog_);
}

void WeightedOit::ensure(int w, int h) {
  if (fbo_ && w <= w_ && h <= h_) return;
  w_ = std::max(w, w_), h_ = std::max(h, h_);
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenTextures(1, &accum_);
    glGenTextures(1, &weight_);
  }
  const GLenum formats[2] = {GL_RGBA16F, GL_R16F};
  const GLuint texs[2] = {accum_, weight_};
  GLint prev = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &prev);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  for (int i = 0; i < 2; ++i) {
    glBindTexture(GL_TEXTURE_2D, texs[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(formats[i]), w_, h_, 0, i ? GL_RED : GL_RGBA, GL_FLOAT,
                 nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D, texs[i],
                           0);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, bufs);
  const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(prev));
  if (!ok)
    throw Error(fmt::format("transparency targets {}x{} (RGBA16F + R16F) are incomplete", w_, h_));
}

bool WeightedOit::available() {
  if (available_ < 0) {
    try {
      ensure(1, 1);
      available_ = 1;
    } catch (const Error&) {
      available_ = 0;
    }
  }
  return available_ == 1;
}

void WeightedOit::begin(const Viewport& vp) {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_);
  ensure(vp.width, vp.height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, vp.width, vp.height);
  glScissor(0, 0, vp.width, vp.height);
  const float zero[4] = {0, 0, 0, 1}, none[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, none);
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
}

void WeightedOit::composite(const Viewport& vp) {
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_));
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(prog_);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, accum_);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, weight_);
  glUniform1i(glGetUniformLocation(prog_, "uAccum"), 2);
  glUniform1i(glGetUniformLocation(prog_, "uWeight"), 3);
  glUniform2i(glGetUniformLocation(prog_, "uOrigin"), vp.x, vp.y);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace sw::render::detail
