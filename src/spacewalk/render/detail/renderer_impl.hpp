#pragma once
/// \file renderer_impl.hpp
/// The GL state behind sw::render::Renderer, shared by the files that implement it: mesh
/// upload (mesh_upload.cpp), level of detail (level_of_detail.cpp), paths and trail
/// (lines.cpp), the draw passes (draw.cpp), the colour bar and other overlay decorations
/// (legend.cpp).
#include <spacewalk/render/detail/gl.hpp>
#include <spacewalk/render/detail/oit.hpp>
#include <spacewalk/render/detail/overlay.hpp>
#include <spacewalk/render/renderer.hpp>

#include <optional>
#include <vector>

namespace sw::render {

namespace detail {

/// The four triangles of a tetrahedron, each opposite one local vertex.
inline constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

/// Polylines in one line-strip buffer (primitive restart between them).
struct LineSet {
  GLuint vao = 0, vbo = 0, cbo = 0, ebo = 0;
  GLsizei count = 0;
  int N = 0, blocks = 1;
  std::vector<double> ambient;  // for the CPU path (N > 16) and the depth range
  size_t npts = 0;
};

}  // namespace detail

struct Renderer::Impl {
  /// \pre a current GL context: compiles the programs
  Impl();
  ~Impl();

  GLuint mesh_prog = 0, line_prog = 0;
  detail::WeightedOit oit;
  detail::Overlay overlay;
  // mesh
  const SimplicialComplex* mesh = nullptr;
  int N = 3, K = 2, blocks = 1;
  bool cpu_path = false;
  GLuint vao = 0, pos_vbo = 0, tan_vbo = 0, col_vbo = 0, tri_ebo = 0, edge_ebo = 0;
  GLuint simplex_tbo = 0, simplex_tex = 0;
  GLsizei tri_count = 0, edge_count = 0;  // index counts
  bool vertex_colors = false, simplex_colors = false, tangents = false;
  std::vector<double> tangent_ambient;  // CPU path: 2 × N per vertex
  void upload_tangents();
  // interaction level of detail: every lod_stride-th simplex's triangles
  GLuint lod_ebo = 0;
  GLsizei lod_count = 0;
  int lod_stride = 1;
  size_t budget = kDefaultTriangleBudget;
  void build_lod();
  // 3-manifolds near the walker: tetrahedra whose bounding sphere reaches into the fade
  // radius, selected on the CPU per frame (O(T·N)), so the faded-out ones cost no fill.
  std::vector<double> tet_center, tet_radius;  // N per tet, 1 per tet (relative to mesh centre)
  GLuint near_ebo = 0;
  GLsizei near_count = 0;
  std::vector<GLuint> near_idx;
  void select_near(const ViewFrame& f, const Vec& center, double fade);
  // lines
  detail::LineSet paths, trail;
  std::vector<Polyline> path_lines;  // as given, for paths_svg
  void upload_lines(detail::LineSet& ls, const std::vector<Polyline>& lines, const Vec& center);

  void set_frame_uniforms(GLuint prog, const ViewFrame& f, const Camera& cam, const Vec& center,
                          int blocks_used, bool identity);
  // the overlay decorations (legend.cpp); ps = the pixel scale of the frame
  void draw_marker(const SceneState& s, const Camera& cam, const DrawOptions& d, const Viewport& vp,
                   float ps);
  void draw_color_bar(const DrawOptions& d, const Viewport& vp, double wlo, double whi,
                      float title_h);
  void draw_path_index_bar(const DrawOptions& d, const Viewport& vp);
  void draw_title(const DrawOptions& d, const Viewport& vp);
};

}  // namespace sw::render
