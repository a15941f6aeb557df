#pragma once
/// \file framebuffer.hpp
/// An offscreen colour + depth target (multisampled, resolved on read) for headless images,
/// the viewer's inset and its reduced-resolution frames.
#include <spacewalk/render/image.hpp>

namespace sw::render {

/// An offscreen target the renderer draws into (see the file comment).
class Framebuffer {
 public:
  /// \param samples  MSAA samples, clamped to what the context offers (0 = none)
  /// \pre a current GL context \throw sw::Error when the target is incomplete
  /// \param width    in pixels
  /// \param height   in pixels
  Framebuffer(int width, int height, int samples = 4);
  /// Deletes the GL objects (the context must still be current).
  ~Framebuffer();
  /// Not copyable: it owns GL objects.
  Framebuffer(const Framebuffer&) = delete;
  /// Not assignable, as it is not copyable.
  Framebuffer& operator=(const Framebuffer&) = delete;
  /// Draw into this target (and set the viewport to all of it).
  void bind();
  /// Resolve and read back as an Image (row 0 at the top).
  /// \return the pixels
  Image read();
  /// Resolve and copy the whole target into framebuffer `target` (0 = the window) with its
  /// lower-left corner at (x, y). \pre `target` is single-sampled (GL forbids blitting into
  /// a multisampled framebuffer)
  /// \param target  a GL framebuffer name (0: the window)
  /// \param x       left edge in target's pixels
  /// \param y       bottom edge in target's pixels
  void blit_to(unsigned target, int x, int y);
  /// The same, scaled (linear filtering) into the rectangle (x, y, w, h) of `target`.
  /// \param target  a GL framebuffer name (0: the window), single-sampled
  /// \param x       left edge in target's pixels
  /// \param y       bottom edge in target's pixels
  /// \param w       width of the rectangle
  /// \param h       height of the rectangle
  void blit_to(unsigned target, int x, int y, int w, int h);
  /// Copy the colour and depth samples of the rectangle (x, y, w, h) into the same rectangle of
  /// `target`, unchanged (a layer drawn once and reused, Layer::kFixed).
  /// \pre target has this target's size and samples
  /// \param target  the framebuffer copied into
  /// \param x       left edge in pixels
  /// \param y       bottom edge in pixels
  /// \param w       width of the rectangle
  /// \param h       height of the rectangle
  void copy_rect_to(Framebuffer& target, int x, int y, int w, int h) const;
  /// \return the MSAA samples of the target (0: none)
  int samples() const { return samples_; }
  /// \return the width in pixels
  int width() const { return w_; }
  /// \return the height in pixels
  int height() const { return h_; }

 private:
  unsigned fbo_ = 0, color_ = 0, depth_ = 0, resolve_fbo_ = 0, resolve_color_ = 0;
  int w_, h_, samples_;
};

}  // namespace sw::render
