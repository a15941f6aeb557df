// The picture of a 3-manifold opened by a cut-away or a slice (cut_view.hpp).
#include <spacewalk/render/cut_view.hpp>
#include <spacewalk/render/detail/gl.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/framebuffer.hpp>

namespace sw::render {

DrawOptions silhouette_options(const DrawOptions& d) {
  DrawOptions o = d;
  o.silhouette = true;
  const Rgba& b = d.background;
  const float lum = 0.2126f * b[0] + 0.7152f * b[1] + 0.0722f * b[2];
  // Slate on a light or a see-through ground, pale on a dark one: a shape, not a depth.
  o.surface_color = b[3] < 1.0f || lum > 0.5f ? Rgba{0.25f, 0.29f, 0.38f, kSilhouetteAlpha}
                                              : Rgba{0.85f, 0.87f, 0.92f, kSilhouetteAlpha};
  return o;
}

Rgba silhouette_pixel(const Rgba& background) {
  DrawOptions d;
  d.background = background;
  const Rgba ink = silhouette_options(d).surface_color;
  Rgba out{0, 0, 0, 1};
  for (int k = 0; k < 3; ++k)
    out[size_t(k)] = background[size_t(k)] * (1 - ink[3]) + ink[size_t(k)] * ink[3];
  return out;
}

DrawOptions cut_surface_options(const DrawOptions& d) {
  DrawOptions o = d;
  o.opacity = 1.0f;
  o.near_radius = 0;
  o.highlight_face = false;
  o.wireframe = false;
  o.silhouette = false;
  o.clear = false;
  return o;
}

void draw_cut_view(Renderer& whole, Renderer& cut, const SceneState& s, const ViewOptions& v,
                   const DrawOptions& d, const Viewport& vp) {
  whole.draw(s, v, silhouette_options(d), vp);
  SceneState cs = s;
  cs.face = -1;  // the cut's triangles are not the manifold's simplices
  DrawOptions c = cut_surface_options(d);
  cut.draw(cs, v, c, vp);
}

Image render_cut_view(Renderer& whole, Renderer& cut, const SceneState& s, const ViewOptions& v,
                      const DrawOptions& d, int width, int height) {
  Framebuffer fb(width, height, 4);
  fb.bind();
  draw_cut_view(whole, cut, s, v, d, {0, 0, width, height});
  Image img = fb.read();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  detail::finish_image(img, d.background);
  return img;
}

}  // namespace sw::render
