#pragma once
/// \file cut_view.hpp
/// How a 3-manifold opened by a cut-away or a slice (cutaway.hpp) is drawn, the same in the
/// viewer, `spacewalk render` and Python's render(): the whole manifold as a faint silhouette
/// (each pixel its projection covers tinted once, so the rest reads as a shape, not as a
/// blend of near and far), then the cut surface over it, opaque and shaded, in its own 4D
/// depth colours, with the trail, the marker and the colour bar.
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>

namespace sw::render {

/// Opacity of the silhouette's tint over the background.
inline constexpr float kSilhouetteAlpha = 0.12f;

/// The silhouette's draw options for a view drawn with `d`: DrawOptions::silhouette in a
/// neutral tint that darkens a light background and lightens a dark one.
/// \param d  the view's draw options (background, clear)
/// \return the options of the silhouette pass
DrawOptions silhouette_options(const DrawOptions& d);

/// The colour of the silhouette over an opaque background: its tint composited once.
/// \param background  the background colour (opaque)
/// \return the silhouette's colour, opaque
Rgba silhouette_pixel(const Rgba& background);

/// The cut surface's draw options for a view drawn with `d`: opaque, every triangle (no fade
/// around the walker), no highlighted face (its triangles are not the manifold's simplices),
/// no wireframe, drawn over the silhouette (no clear).
/// \param d  the view's draw options
/// \return the options of the cut surface's pass
DrawOptions cut_surface_options(const DrawOptions& d);

/// Draw the opened 3-manifold into the viewport `vp` of the bound framebuffer: the silhouette
/// of `whole`, then `cut` over it (file comment), while the user walks as when idle, so the
/// rest never blinks out of the picture.
/// \pre `cut` holds a cut-away or slice of `whole`'s mesh, set at its scale
///      (Renderer::set_mesh(c, bounds) with whole's centre and radius)
/// \param whole  the renderer of the 3-manifold
/// \param cut    the renderer of its cut-away or slice
/// \param s      the walker's frame, face and marker
/// \param v      the projection and camera
/// \param d      the view's draw options
/// \param vp     the pixel rectangle
void draw_cut_view(Renderer& whole, Renderer& cut, const SceneState& s, const ViewOptions& v,
                   const DrawOptions& d, const Viewport& vp);

/// The same into an offscreen image, as Renderer::render_image.
/// \pre a current GL context and the precondition of draw_cut_view
/// \param whole   the renderer of the 3-manifold
/// \param cut     the renderer of its cut-away or slice
/// \param s       the walker's frame, face and marker
/// \param v       the projection and camera
/// \param d       the view's draw options
/// \param width   in pixels
/// \param height  in pixels
/// \return the image
Image render_cut_view(Renderer& whole, Renderer& cut, const SceneState& s, const ViewOptions& v,
                      const DrawOptions& d, int width, int height);

}  // namespace sw::render
