#pragma once
/// \file renderer_impl.hpp
/// The GL state behind sw::render::Renderer, shared by the files that implement it: mesh
/// upload (mesh_upload.cpp), level of detail (level_of_detail.cpp), paths and trail
/// (lines.cpp), the draw passes (draw.cpp), the colour bar and other overlay decorations
/// (legend.cpp).
#include <spacewalk/render/detail/gl.hpp>
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/oit.hpp>
#include <spacewalk/render/detail/overlay.hpp>
#include <spacewalk/render/renderer.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace sw::render {

namespace detail {

/// The four triangles of a tetrahedron, each opposite one local vertex.
inline constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

/// Append the triangle records (v0, v1, v2, simplex) of simplex s: the triangle itself
/// (K = 2) or the four faces of the tetrahedron (K = 3).
void append_triangle_records(const SimplicialComplex& mesh, Index s,
                             std::vector<std::int32_t>& out);

/// The simplices of `mesh` in Morton order of their centroids' first four coordinates within
/// the sphere (center, radius): neighbours in the list are neighbours in space.
std::vector<Index> spatial_order(const SimplicialComplex& mesh, const Vec& center, double radius);

/// Texture units of the data textures (the overlay uses 1, the transparency composite 2, 3).
enum Unit : int {
  kUnitPoints = 4,    ///< point coordinates (uPoints)
  kUnitTangents = 5,  ///< tangent planes (uTangents)
  kUnitColors = 6,    ///< per-point colours (uVertexColors, uPointColors)
  kUnitSimplex = 7,   ///< per-simplex colours (uSimplexColors)
  kUnitRecords = 8,   ///< triangle or segment records (uTris, uSegs)
};

/// Polylines in R^N: their points (vec4 blocks), one colour per point and one record per
/// segment.
struct LineSet {
  DataTexture points, colors, segs{DataTexture::Kind::kInt};
  GLsizei count = 0;  ///< segments
  int N = 0, blocks = 1;
  std::vector<double> ambient;  // for the CPU path (N > 16) and the depth range
  size_t npts = 0;
};

/// A read-back image as a picture: straight alpha over a see-through `background`, every
/// pixel opaque over an opaque one.
void finish_image(Image& img, const Rgba& background);

}  // namespace detail

struct Renderer::Impl {
  /// \pre a current GL context: compiles the programs
  Impl();
  ~Impl();

  GLuint mesh_prog = 0, line_prog = 0;
  GLuint vao = 0;  // no attributes: every stage reads data textures
  detail::WeightedOit oit;
  detail::Overlay overlay;
  // mesh
  const SimplicialComplex* mesh = nullptr;
  long mesh_uploads = 0;
  int N = 3, K = 2, blocks = 1;
  bool cpu_path = false;
  detail::DataTexture positions, tangent_tex, vertex_color_tex, simplex_color_tex;
  detail::DataTexture tris{detail::DataTexture::Kind::kInt};   // every triangle: (v0, v1, v2, s)
  detail::DataTexture edges{detail::DataTexture::Kind::kInt};  // every edge: (a, b, 0, 0)
  GLsizei tri_count = 0, edge_count = 0;
  /// Upload the edges on first use (a wireframe; a curve's segments at set_mesh): sorting the
  /// unique edges of a large surface costs more than the rest of its upload.
  void upload_edges();
  bool edges_ready = false;
  // The triangle records' vertices as an element array, in the records' order: an indexed
  // draw lets the vertex stage shade a vertex once for the triangles around it instead of
  // once per corner (flat shading without per-simplex colours needs no more than the vertex).
  GLuint tri_index = 0;
  size_t index_bytes = 0;
  /// Draw records [first, first + count) through `buffer`, the element array of their
  /// vertices (mesh program current, its uIndexed set to 1 by the caller).
  void draw_indexed(GLuint buffer, GLsizei first, GLsizei count);
  /// Upload `index` into element array `buffer` (made when 0); \return its bytes
  size_t upload_index(GLuint& buffer, const std::vector<std::int32_t>& records);
  // Spatial chunks of the triangle records for view culling: the records of a mesh of at
  // least kCulledRecords are stored simplex by simplex in a spatial order (spatial_order), so
  // runs of kChunkRecords consecutive records are compact; each run has its bounding sphere in
  // R^N, relative to the mesh centre. A smaller mesh keeps its file order and is drawn whole.
  static constexpr GLsizei kChunkRecords = 256, kCulledRecords = 64 * kChunkRecords;
  std::vector<std::int32_t> simplex_slot;          // simplex -> its place in that order
  std::vector<double> chunk_center, chunk_radius;  // N per chunk, 1 per chunk
  // scale: the object radius (the rounding margin)
  void build_chunks(const std::vector<std::int32_t>& records, const Vec& center, double scale);
  /// The record ranges (first, count) of the chunks whose sphere reaches into the view
  /// volume of frame `f` and camera `cam`, neighbours merged.
  std::vector<std::pair<GLsizei, GLsizei>> visible_ranges(const ViewFrame& f, const Camera& cam,
                                                          const Vec& center) const;
  size_t last_drawn = 0;  // surface triangles of the last draw()
  // Level of detail of the far surface (K = 2, meshes with chunks): each group of
  // kGroupChunks consecutive chunks has kDetailLevels coarser versions, its vertices clustered
  // in cells of 2, 4, … mean edge lengths while those it shares with other groups or the
  // mesh's boundary stay where they are (so groups of any level meet without cracks); a
  // version is drawn where no vertex leaves the surface by more than DrawOptions::detail_px
  // pixels nor slides along it by more than kSlide times that.
  static constexpr GLsizei kGroupChunks = 16;
  static constexpr int kDetailLevels = 2;
  static constexpr double kSlide = 3.0;
  struct CoarseRange {
    GLsizei first = 0, count = 0;  // its records in coarse_tris
    double error = 0;              // the largest distance a vertex moved (mesh units, R^N)
    double off = 0;  // the largest distance of a moved vertex from its triangles' planes
  };
  std::vector<CoarseRange> coarse;                 // group g, level l at g · kDetailLevels + l
  std::vector<double> group_center, group_radius;  // N per group, 1 per group
  detail::DataTexture coarse_tris{detail::DataTexture::Kind::kInt};
  GLuint coarse_index = 0;  // coarse_tris' vertices as an element array
  void build_coarse(const std::vector<std::int32_t>& records);
  /// What the surface pass draws of a view: record ranges (first, count) of `tris` and of
  /// `coarse_tris`, the chunks outside the view volume left out when `cull`, a coarse
  /// version for a group wherever one is within `detail_px` pixels in viewport `vp`.
  struct SurfaceRanges {
    std::vector<std::pair<GLsizei, GLsizei>> fine, coarse;
  };
  SurfaceRanges surface_ranges(const ViewFrame& f, const Camera& cam, const Vec& center,
                               const Viewport& vp, double detail_px, bool cull) const;
  bool vertex_colors = false, simplex_colors = false, tangents = false;
  std::vector<double> tangent_ambient;  // CPU path: 2 × N per vertex
  void upload_tangents();
  // interaction level of detail: every lod_stride-th simplex's triangles
  detail::DataTexture lod_tris{detail::DataTexture::Kind::kInt};
  GLsizei lod_count = 0;
  size_t budget = kDefaultTriangleBudget;
  void build_lod();
  // 3-manifolds near the walker: tetrahedra whose bounding sphere reaches into the fade
  // radius, selected on the CPU per frame (O(T·N)), so the faded-out ones cost no fill.
  std::vector<double> tet_center, tet_radius;  // N per tet, 1 per tet (relative to mesh centre)
  detail::DataTexture near_tris{detail::DataTexture::Kind::kInt};
  GLsizei near_count = 0;
  std::vector<std::int32_t> near_rec;
  void select_near(const ViewFrame& f, const Vec& center, double fade);
  // 3-manifolds' silhouette: their boundary and fold faces in the current view (per frame)
  detail::DataTexture outline_tris{detail::DataTexture::Kind::kInt};
  GLsizei outline_count = 0;
  std::vector<std::int32_t> outline_rec;
  void select_outline(const ViewFrame& f, const Camera& cam);
  // lines
  detail::LineSet paths, trail;
  std::vector<Polyline> path_lines;  // as given, for paths_svg
  void upload_lines(detail::LineSet& ls, const std::vector<Polyline>& lines, const Vec& center);

  void set_frame_uniforms(GLuint prog, const ViewFrame& f, const Camera& cam, const Vec& center,
                          int blocks_used, bool identity);
  /// Bind the mesh's point, tangent and colour textures to their units.
  void bind_mesh_textures();
  /// Draw `count` records of `records` from record `first` with program `prog` (current):
  /// `corners` = 3 per triangle (mesh program), 6 per segment (line program, two triangles).
  void draw_records(GLuint prog, detail::DataTexture& records, GLsizei first, GLsizei count,
                    int corners);
  /// N > 16: the first four view rows of the mesh's vertices in frame `f`, computed on the CPU
  /// and uploaded (the documented fallback where the shader's view is too small).
  void upload_cpu_view(const ViewFrame& f);
  /// The silhouette pass (DrawOptions::silhouette): every triangle flat, each pixel once.
  void draw_silhouette(const ViewFrame& f, const Camera& cam, const Vec& center,
                       const DrawOptions& d);
  // the overlay decorations (legend.cpp); ps = the pixel scale of the frame
  void draw_marker(const SceneState& s, const Camera& cam, const DrawOptions& d, const Viewport& vp,
                   float ps);
  /// The depth colour bar over [wlo, whi], labelled in the rounding of bar_labels.hpp for
  /// data of size `scale` (the object radius).
  void draw_color_bar(const DrawOptions& d, const Viewport& vp, double wlo, double whi,
                      double scale, float title_h);
  void draw_path_index_bar(const DrawOptions& d, const Viewport& vp);
  void draw_title(const DrawOptions& d, const Viewport& vp);
};

}  // namespace sw::render
