#pragma once
/// \file oit.hpp
/// Weighted blended order-independent transparency (McGuire & Bavoil 2013) for translucent
/// sheets: the surface pass writes premultiplied colour and revealage into two single-sampled
/// side targets (grown to the largest viewport drawn), then one full-screen pass composites
/// their weighted mean over what the target already holds.
#include <spacewalk/render/detail/gl.hpp>
#include <spacewalk/render/renderer.hpp>

namespace sw::render::detail {

class WeightedOit {
 public:
  /// \pre a current GL context
  WeightedOit();
  ~WeightedOit();
  WeightedOit(const WeightedOit&) = delete;
  WeightedOit& operator=(const WeightedOit&) = delete;

  /// Whether this context can render to the half-float targets (WebGL2 needs
  /// EXT_color_buffer_float); checked once.
  bool available();
  /// Bind and clear the side targets for a viewport of vp's size and set their blending; the
  /// framebuffer bound before is remembered for composite(). \throw sw::Error when the
  /// targets are incomplete
  void begin(const Viewport& vp);
  /// Back to the remembered framebuffer and viewport `vp`; blend the layers over it.
  void composite(const Viewport& vp);

 private:
  void ensure(int w, int h);

  GLuint prog_ = 0, vao_ = 0;
  // accumulation (RGB sum, revealage in A) and weight sum
  GLuint fbo_ = 0, accum_ = 0, weight_ = 0;
  int w_ = 0, h_ = 0;
  GLint target_ = 0;
  int available_ = -1;  // unknown, 0, 1
};

}  // namespace sw::render::detail
