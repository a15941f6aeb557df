#pragma once
/// \file headless_frames.hpp
/// Frames of a session drawn offscreen, as `spacewalk walk` records them: the walking view
/// over the whole image and, when the inset is on and the image is large enough, the global
/// view in its top-right corner. The mesh is uploaded once, when the recorder is made; a frame
/// sends the view (uniforms) and re-uploads only the trail and the family, when they changed.
/// The inset's surface is drawn once and kept while its view and options stay the same (a
/// walk moves only the marker, the current face and the trail there); each frame copies it
/// and draws the walker's layer over it (render::Layer), the same picture as drawing it all.
#include <spacewalk/app/session.hpp>
#include <spacewalk/render/framebuffer.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>

#include <memory>
#include <vector>

namespace sw::app {

/// Draws frames of a session offscreen with one renderer that keeps the mesh uploaded.
class HeadlessFrames {
 public:
  /// \param s       the session drawn; it must outlive the recorder and keep its mesh
  /// \param width   image width in pixels
  /// \param height  image height in pixels
  /// \pre a current GL context (render::make_headless_context), width, height >= 1
  /// \throw sw::Error on GL errors (a mesh too large for the context's textures)
  HeadlessFrames(const Session& s, int width, int height);

  /// Draw the session's current state and read it back (top row first).
  /// \return the frame, width × height
  render::Image draw();

  /// The renderer (its upload statistics, its mesh).
  /// \return the recorder's renderer
  const render::Renderer& renderer() const { return renderer_; }
  /// Surface triangles the last frame sent through the vertex stage (after culling; the
  /// inset's only when its surface was drawn again).
  /// \return the triangle count
  size_t drawn_triangles() const { return drawn_; }
  /// Times the inset's surface has been drawn since the recorder was made.
  /// \return the count
  long inset_redraws() const { return inset_redraws_; }

 private:
  const Session& session_;
  int width_, height_;
  render::Renderer renderer_;
  render::Framebuffer fb_;
  std::unique_ptr<render::Framebuffer> inset_fb_;  // the inset's fixed layer, fb_'s size
  std::vector<double> inset_key_;                  // what it was drawn with
  render::DrawOptions inset_draw_;
  unsigned long trail_v_ = ~0ul, family_v_ = ~0ul, mesh_v_;
  size_t drawn_ = 0;
  long inset_redraws_ = 0;
};

}  // namespace sw::app
