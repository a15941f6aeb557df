#pragma once
/// \file renderer.hpp
/// The renderer shared by the viewer, the headless commands and the web page: OpenGL 3.3 core
/// on the desktop, OpenGL ES 3.0 / WebGL2 in the browser, from the same shader sources
/// (detail/shaders.hpp lists the rules they follow).
///
/// The mesh is uploaded ONCE: vertex coordinates (relative to the mesh centre, as floats)
/// go to a data texture in up to four vec4 blocks per vertex, so N ≤ 16 needs no CPU work per
/// frame; each frame only the first four rows of the walker's N×N view frame (as four mat4
/// column blocks) and the origin are sent as uniforms, and the vertex shader computes
/// v = R (V − P), the 4D→3D projection and the 3D camera (view.hpp has the same maths on the
/// CPU). Each triangle corner reads its triangle's record (vertices, simplex) from another
/// data texture, so per-simplex colours, the level of detail and the tetrahedra near the
/// walker are only different record lists. For N > 16 the documented fallback transforms the
/// vertices on the CPU each frame (O(V·N)) into one vec4 and draws with an identity frame.
///
/// What is drawn: the surface (flat shading from screen-space derivatives, or
/// smooth from per-vertex tangent planes carried through the projection's Jacobian),
/// transparency, optional wireframe, the current face highlighted, 4D depth colour (blue
/// near → red far along w) with a labelled colour bar, curves (K=1) as lines, 3-manifolds
/// (K=3) as the translucent faces of the tetrahedra near the walker, the trail polyline,
/// path families as lines or shaded tubes, and the interest-point marker.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/mesh/bounds.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/render/colormap.hpp>
#include <spacewalk/render/framebuffer.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/view.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace sw::render {

/// Flat shading (one normal per triangle, from screen-space derivatives) or smooth (per-vertex
/// tangent planes carried through the projection).
enum class Shading { kFlat, kSmooth };

/// Which part of a frame draw() draws. A view whose camera and options stay the same while the
/// walker moves (the global inset) keeps its fixed layer and draws only the walker's layer
/// over a copy of it each frame: the two layers are the passes of kAll, in the same order.
enum class Layer {
  kAll,    ///< everything
  kFixed,  ///< clear, then the surface or curve alone (no current face, lines or overlay)
  kWalker  ///< the rest, over a target holding the fixed layer (nothing is cleared)
};

/// Relative margin auto-fitting leaves around the drawn object (fraction of the half-image).
inline constexpr double kFitMargin = 0.06;

/// Paths set_paths() keeps in their own colours; a larger family is coloured by its index
/// (a palette that repeated would make paths 1 and 13 look alike) and labelled by a bar.
inline constexpr size_t kDistinctPathColors = 12;

/// A polyline in R^N (a trail, a traced geodesic).
struct Polyline {
  int dimension = 3;                   ///< N of the points
  std::vector<double> points;          ///< dimension per point
  Rgba color{0.9f, 0.3f, 0.1f, 1.0f};  ///< its colour (kept unless a family is coloured by index)
  /// \return the number of points
  size_t size() const { return dimension > 0 ? points.size() / dimension : 0; }
};

/// What one draw() shows, and in which colours and sizes.
struct DrawOptions {
  bool surface = true;               ///< draw the simplices (surface / curve / tetrahedra)
  bool wireframe = false;            ///< edges of the mesh
  Shading shading = Shading::kFlat;  ///< flat or smooth shading
  float opacity = 1.0f;              ///< surface alpha (1 = opaque)
  /// Translucent surfaces (opacity < 1, 3-manifolds) by weighted blended order-independent
  /// transparency (McGuire & Bavoil 2013) instead of blending in drawing order.
  bool oit = true;
  bool depth_color = false;                 ///< colour by 4D depth w (blue near → red far)
  ColorMap colormap = ColorMap::kCoolwarm;  ///< the map of the depth colour
  bool color_bar = true;                    ///< with depth_color: draw the labelled bar
  bool mesh_colors = true;         ///< use the file's vertex / simplex colours when present
  bool highlight_face = true;      ///< current simplex in the highlight colour
  bool marker = true;              ///< interest-point marker at P
  bool trail = true;               ///< the walker's trail (set_trail())
  bool paths = true;               ///< the path families (set_paths())
  bool tubes = false;              ///< paths as shaded tubes instead of thin lines
  bool paths_depth_color = false;  ///< colour the paths by 4D depth too
  /// More than kDistinctPathColors paths (coloured by index): a "path index" bar at the
  /// bottom left, labelled 0 and n − 1.
  bool path_index_bar = true;
  float line_px = 2.0f;  ///< path / curve line width in pixels (at 768 px)
  float tube_px = 7.0f;  ///< tube width in pixels (at 768 px)
  /// Multiplier of every pixel size (lines, tubes, marker, text); <= 0 = automatic, so the
  /// sizes above hold for a 768-pixel image and grow with larger ones.
  float px_scale = 0.0f;
  /// X-ray: the current face, the trail and the paths are drawn again where other sheets hide
  /// them, at `xray_alpha`, so the walker is never lost behind the 3D projection's sheets.
  bool xray = true;
  float xray_alpha = 0.4f;  ///< opacity of the x-ray copies
  /// 3-manifolds: tetrahedra farther than this (object radii, in view coordinates) from P fade
  /// out; <= 0 draws every tetrahedron (whole-object views).
  float near_radius = 0.45f;
  /// Fixed 4D depth range for the colour map [lo, hi] (absolute w); lo >= hi = automatic
  /// (the w range of the mesh and the paths in the current frame).
  /// \var depth_lo
  /// the near end of that range
  float depth_lo = 0.0f, depth_hi = 0.0f;  ///< the far end of that range
  /// Interaction level of detail: draw the decimated index buffer (every k-th simplex, k
  /// chosen at upload to meet Renderer::triangle_budget()) instead of the whole mesh, and no
  /// wireframe, when the mesh is over the budget. The viewer sets it while the user walks or
  /// drags and draws the full mesh when idle.
  bool reduced = false;
  /// Only the silhouette: every simplex flat in surface_color (its alpha the tint's strength),
  /// each pixel tinted once however many sheets or tetrahedra cover it, with no shading, lines,
  /// marker or overlay; what a 3-manifold opened by a cut-away or a slice shows of the rest.
  bool silhouette = false;
  Rgba surface_color{0.78f, 0.76f, 0.68f, 1.0f};  ///< surfaces and tetrahedra without file colours
  Rgba curve_color{0.14f, 0.20f, 0.34f, 1.0f};    ///< curves (K = 1): dark, to read on light ground
  Rgba highlight_color{1.0f, 0.85f, 0.1f, 1.0f};  ///< the current simplex
  Rgba wire_color{0.15f, 0.15f, 0.18f, 0.6f};     ///< the wireframe
  Rgba trail_color{0.95f, 0.45f, 0.05f, 1.0f};    ///< the trail
  Rgba marker_color{0.9f, 0.05f, 0.05f, 1.0f};    ///< the interest-point marker
  /// Alpha < 1 makes a translucent image (render_image returns straight, not premultiplied,
  /// alpha); with alpha 1 every pixel is opaque.
  Rgba background{1.0f, 1.0f, 1.0f, 1.0f};
  bool clear = true;          ///< clear the viewport first
  std::string title;          ///< optional caption drawn at the top left
  Layer layer = Layer::kAll;  ///< which passes to draw (Layer)
  /// Skip the spatial chunks of the surface whose bounding sphere lies wholly outside the
  /// view volume (the same picture, fewer triangles through the vertex stage).
  bool cull = true;
  /// Level of detail of the far surface (K = 2, large meshes): a group of chunks is drawn
  /// from a coarser version of itself (its vertices clustered, its border kept) wherever no
  /// vertex leaves the surface by more than this many pixels (nor slides along it by more
  /// than three times that); the surface near the walker keeps every triangle; 0: all.
  float detail_px = 1.0f;
  /// \param o  other options \return whether every option is the same
  bool operator==(const DrawOptions& o) const = default;
};

/// What the walker says about this frame.
struct SceneState {
  ViewFrame frame = ViewFrame::identity(3);  ///< the view frame to draw through (origin = P)
  Index face = -1;                           ///< current simplex (highlighted), -1 = none
  bool marker_at_origin = true;              ///< marker at the frame's origin (the interest point)
  Vec marker_point;                          ///< otherwise this ambient point, when non-empty
};

/// Pixel rectangle of the target, origin at the BOTTOM left (GL convention).
struct Viewport {
  /// \var x
  /// left edge in pixels
  /// \var y
  /// bottom edge in pixels
  /// \var width
  /// its width in pixels
  int x = 0, y = 0, width = 1, height = 1;  ///< its height in pixels
};

/// Draws a simplicial complex through a walker's view frame with OpenGL (see the file comment).
class Renderer {
 public:
  /// Compiles the shaders. \pre a current GL 3.3 core context \throw sw::Error on GL errors
  Renderer();
  /// Deletes the GL objects (the context must still be current).
  ~Renderer();
  /// Not copyable: it owns GL objects.
  Renderer(const Renderer&) = delete;
  /// Not assignable, as it is not copyable.
  Renderer& operator=(const Renderer&) = delete;

  /// Upload the mesh once (positions, colours, edges; tangent planes lazily for smooth
  /// shading). The complex must outlive the renderer or the next set_mesh.
  /// \param c  the complex (K = 1, 2 or 3)
  void set_mesh(const SimplicialComplex& c);
  /// The same, at the scale of another object: camera and 4D eye distances, fade radii and
  /// the depth padding are in `bounds`' radius, as for the object `c` is cut from (a cut-away
  /// or slice drawn with the 3-manifold it opens). \pre bounds.center has c's dimension
  /// \param c       the complex (K = 1, 2 or 3)
  /// \param bounds  the bounding sphere whose radius sets the scale
  void set_mesh(const SimplicialComplex& c, const BoundingSphere& bounds);
  /// The mesh of the last set_mesh(), or null.
  /// \return the complex, or nullptr before the first set_mesh()
  const SimplicialComplex* mesh() const;
  /// Triangle budget of the interaction level of detail (DrawOptions::reduced); rebuilds the
  /// decimated index buffer of the current mesh. 0 = no decimation.
  /// \param triangles  the budget
  void set_triangle_budget(size_t triangles);
  /// \return the triangle budget of the level of detail (0: no decimation)
  size_t triangle_budget() const;
  /// Triangles drawn for the surface with / without DrawOptions::reduced (K = 3: 4 per tet).
  /// \param reduced  with the level of detail
  /// \return the triangle count
  size_t drawn_triangles(bool reduced) const;
  /// Surface triangles the last draw() sent through the vertex stage, after the chunks
  /// outside the view were culled (DrawOptions::cull) and the far ones drawn coarser
  /// (DrawOptions::detail_px).
  /// \return the triangle count
  size_t last_drawn_triangles() const;
  /// Path families (replaces the previous set). More than kDistinctPathColors paths are
  /// recoloured by index, path i of n at viridis((i / (n − 1)) · 0.85) (the light end left
  /// out to stay readable on white), so every path has its own colour.
  /// \param paths  the paths, in R^N of the mesh
  void set_paths(const std::vector<Polyline>& paths);
  /// The walker's trail (small; re-uploaded when it changes).
  /// \param trail  the trail, in R^N of the mesh
  void set_trail(const Polyline& trail);

  /// What the renderer has sent to GL since it was made: a frame sends its view as uniforms,
  /// so after set_mesh() the mesh bytes grow only for 3-manifolds (the tetrahedra near the
  /// walker), the N > 16 fallback, the first smooth-shaded frame (tangent planes) and the
  /// first wireframe (the edges).
  struct UploadStats {
    long mesh_uploads = 0;  ///< set_mesh() calls
    size_t mesh_bytes = 0;  ///< the mesh's data: points, tangents, colours, records, indices
    size_t line_bytes = 0;  ///< the trail and the paths
  };
  /// \return what has been sent so far
  UploadStats upload_stats() const;

  /// Draw into the viewport `vp` of the bound framebuffer.
  /// \param s   the walker's frame, face and marker
  /// \param v   the projection and camera
  /// \param d   what to draw and how
  /// \param vp  the pixel rectangle
  void draw(const SceneState& s, const ViewOptions& v, const DrawOptions& d, const Viewport& vp);

  /// Convenience for headless use: draw into an offscreen target and read it back.
  /// \param s       the walker's frame, face and marker
  /// \param v       the projection and camera
  /// \param d       what to draw and how
  /// \param width   in pixels
  /// \param height  in pixels
  /// \return the image
  Image render_image(const SceneState& s, const ViewOptions& v, const DrawOptions& d, int width,
                     int height);

  /// Bounding sphere of the mesh (centre in R^N, radius > 0).
  /// \return the centre
  const Vec& center() const { return center_; }
  /// \return the radius of the mesh's bounding sphere (> 0)
  double radius() const { return radius_; }
  /// The 4D depth range used for colouring at frame `f` (see DrawOptions::depth_lo): the
  /// fixed range when given, else the w range of the mesh vertices and path points (N >= 4;
  /// a small symmetric range around 0 in R^3, where nothing has depth).
  /// \param f  the view frame
  /// \param d  the draw options (their fixed range)
  /// \return (near, far) in w
  std::pair<double, double> depth_range(const ViewFrame& f, const DrawOptions& d) const;

  /// Camera distance (object radii, ViewOptions::distance) at which every mesh vertex, as
  /// projected through `s.frame` and `v` (its own distance ignored), lies inside the image of
  /// aspect `aspect` with a relative `margin` to each border.
  /// \pre a mesh is set; aspect > 0; 0 <= margin < 1
  /// \param s       the frame the mesh is seen through
  /// \param v       the view (its distance ignored)
  /// \param aspect  width / height of the image
  /// \param margin  fraction of the half-image kept free at each border
  /// \return the distance in object radii
  double fit_distance(const SceneState& s, const ViewOptions& v, double aspect,
                      double margin = kFitMargin) const;
  /// Pixels the depth colour bar and its labels take at the right of a width×height image
  /// drawn with `d` (0 when none is drawn); with title_height(), what a fitted view keeps
  /// clear through ViewOptions::shift_x / shift_y.
  /// \param s       the frame (its depth range sets the labels)
  /// \param d       the draw options
  /// \param width   in pixels
  /// \param height  in pixels
  /// \return the width in pixels
  float color_bar_width(const SceneState& s, const DrawOptions& d, int width, int height);
  /// Pixels the title takes at the top of an image `height` pixels high (0 without one).
  /// \param d       the draw options (their title)
  /// \param height  in pixels
  /// \return the height in pixels
  float title_height(const DrawOptions& d, int height) const;
  /// Frame a whole width×height image drawn with `d`: the view centre moves clear of the
  /// colour bar and the title, and the camera distance is fitted (fit_distance) to the rest.
  /// \param s       the frame
  /// \param v       the view; its shift and distance are set
  /// \param d       the draw options
  /// \param width   in pixels
  /// \param height  in pixels
  void fit_view(const SceneState& s, ViewOptions& v, const DrawOptions& d, int width, int height);

  /// The paths of set_paths() as SVG: projected through the same camera as draw() into a
  /// width×height image, one `<polyline>` per path (more where a path passes behind the 3D
  /// camera) in its colour and at the image's line or tube width, clipped to the image.
  /// \param s       the frame
  /// \param v       the view
  /// \param d       the draw options
  /// \param width   in pixels
  /// \param height  in pixels
  /// \return the SVG document
  std::string paths_svg(const SceneState& s, const ViewOptions& v, const DrawOptions& d, int width,
                        int height) const;

  /// Pick the simplex under pixel (px, py) (origin top-left of viewport `vp`) by casting on
  /// the CPU through the same projection; K=2 only. \return false when nothing is hit.
  /// \param s            the frame
  /// \param v            the view
  /// \param vp           the viewport
  /// \param px           pixel column
  /// \param py           pixel row
  /// \param face         set to the nearest triangle hit (−1 when none)
  /// \param barycentric  set to the point's 3 barycentrics in it
  bool pick(const SceneState& s, const ViewOptions& v, const Viewport& vp, double px, double py,
            Index& face, Vec& barycentric) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Vec center_;
  double radius_ = 1.0;
};

/// Default interaction budget: the triangle count that keeps walking interactive on a
/// software rasterizer (Mesa llvmpipe); frame times per mesh size are in docs/BENCHMARKS.md.
inline constexpr size_t kDefaultTriangleBudget = 20000;

}  // namespace sw::render
