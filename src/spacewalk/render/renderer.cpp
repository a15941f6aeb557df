// The GL 3.3 core renderer (see renderer.hpp for what it draws and why it is shaped so).
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/bounds.hpp>
#include <spacewalk/render/bar_labels.hpp>
#include <spacewalk/render/detail/font.hpp>
#include <spacewalk/render/detail/shaders.hpp>
#include <spacewalk/render/font_file.hpp>
#include <spacewalk/render/renderer.hpp>

#include <epoxy/gl.h>
#include <fmt/format.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>

namespace sw::render {
namespace {

constexpr GLuint kRestart = 0xFFFFFFFFu;
constexpr int kMaxGpuBlocks = 4;  // N <= 16 transformed on the GPU

GLuint compile(GLenum type, const std::string& src, const char* what) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw Error(fmt::format("GL shader '{}' does not compile: {}", what, log));
  }
  return s;
}

GLuint link(const std::string& vs, const std::string& gs, const std::string& fs, const char* what) {
  GLuint p = glCreateProgram();
  GLuint a = compile(GL_VERTEX_SHADER, vs, what), c = compile(GL_FRAGMENT_SHADER, fs, what), b = 0;
  glAttachShader(p, a);
  glAttachShader(p, c);
  if (!gs.empty()) {
    b = compile(GL_GEOMETRY_SHADER, gs, what);
    glAttachShader(p, b);
  }
  glLinkProgram(p);
  glDeleteShader(a);
  glDeleteShader(c);
  if (b) glDeleteShader(b);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    throw Error(fmt::format("GL program '{}' does not link: {}", what, log));
  }
  return p;
}

int blocks_for(int n) {
  return std::max(1, (n + 3) / 4);
}

// Points (N doubles each) minus the centre, padded into `blocks` vec4s per point.
std::vector<float> pack(const double* pts, size_t count, int N, int blocks, const Vec& center,
                        bool sub) {
  std::vector<float> out(count * blocks * 4, 0.0f);
  for (size_t i = 0; i < count; ++i)
    for (int k = 0; k < N; ++k)
      out[i * blocks * 4 + k] = float(pts[i * N + k] - (sub ? center[k] : 0.0));
  return out;
}

// CPU fallback for N > 16: first four view rows applied on the CPU.
std::vector<float> cpu_view4(const double* pts, size_t count, int N, const Mat& R,
                             const Vec& shift) {
  std::vector<float> out(count * 4, 0.0f);
  const int rows = std::min<int>(4, R.rows());
  for (size_t i = 0; i < count; ++i) {
    Eigen::Map<const Vec> p(pts + i * N, N);
    for (int r = 0; r < rows; ++r) out[i * 4 + r] = float(R.row(r).dot(p - shift));
  }
  return out;
}

void bind_blocks(GLuint vbo, int first_loc, int blocks, size_t offset_floats = 0,
                 int stride_blocks = 0) {
  if (!stride_blocks) stride_blocks = blocks;
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  for (int j = 0; j < kMaxGpuBlocks; ++j) {
    if (j < blocks) {
      glEnableVertexAttribArray(first_loc + j);
      glVertexAttribPointer(
          first_loc + j, 4, GL_FLOAT, GL_FALSE, stride_blocks * 16,
          reinterpret_cast<void*>((offset_floats + size_t(j) * 4) * sizeof(float)));
    } else {
      glDisableVertexAttribArray(first_loc + j);
      glVertexAttrib4f(first_loc + j, 0, 0, 0, 0);
    }
  }
}

struct LineSet {
  GLuint vao = 0, vbo = 0, cbo = 0, ebo = 0;
  GLsizei count = 0;
  int N = 0, blocks = 1;
  std::vector<double> ambient;  // for the CPU path (N > 16) and the depth range
  size_t npts = 0;
};

}  // namespace

Rgba depth_colormap(double t, ColorMap m) {
  t = std::clamp(t, 0.0, 1.0);
  // The same control points as glsl::kColormap (piecewise linear in five stops).
  static const float kCool[5][3] = {{0.230f, 0.299f, 0.754f},
                                    {0.552f, 0.690f, 0.996f},
                                    {0.866f, 0.866f, 0.866f},
                                    {0.957f, 0.604f, 0.482f},
                                    {0.706f, 0.016f, 0.150f}};
  static const float kViridis[5][3] = {{0.267f, 0.005f, 0.329f},
                                       {0.229f, 0.322f, 0.546f},
                                       {0.128f, 0.567f, 0.551f},
                                       {0.369f, 0.789f, 0.383f},
                                       {0.993f, 0.906f, 0.144f}};
  if (m == ColorMap::kBlueWhiteRed) {
    const float a = float(t < 0.5 ? 2 * t : 2 * t - 1);
    if (t < 0.5) return {0.1f + 0.9f * a, 0.2f + 0.8f * a, 1.0f, 1.0f};
    return {1.0f, 1.0f - 0.9f * a, 1.0f - 0.9f * a, 1.0f};
  }
  const auto& c = m == ColorMap::kViridis ? kViridis : kCool;
  const double s = t * 4;
  const int i = std::min(3, int(s));
  const float f = float(s - i);
  return {c[i][0] + (c[i + 1][0] - c[i][0]) * f, c[i][1] + (c[i + 1][1] - c[i][1]) * f,
          c[i][2] + (c[i + 1][2] - c[i][2]) * f, 1.0f};
}

Rgba path_index_color(size_t i, size_t n) {
  return depth_colormap(n > 1 ? 0.85 * double(i) / double(n - 1) : 0.0, ColorMap::kViridis);
}

ColorMap parse_colormap(const std::string& name) {
  if (name == "coolwarm") return ColorMap::kCoolwarm;
  if (name == "viridis") return ColorMap::kViridis;
  if (name == "bwr") return ColorMap::kBlueWhiteRed;
  throw ArgumentError(
      fmt::format("colour map '{}': expected coolwarm (default), viridis or bwr", name));
}

// ---------------------------------------------------------------- Framebuffer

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

// ---------------------------------------------------------------- Renderer

namespace {

/// (Re)fill an index buffer, creating it on first use; returns the index count. Bound through
/// GL_COPY_WRITE_BUFFER so the VAO's element binding is left alone.
GLsizei upload_indices(GLuint& ebo, const std::vector<GLuint>& idx, GLenum usage) {
  if (!ebo) glGenBuffers(1, &ebo);
  glBindBuffer(GL_COPY_WRITE_BUFFER, ebo);
  glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(idx.size() * sizeof(GLuint)), idx.data(), usage);
  glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
  return GLsizei(idx.size());
}

}  // namespace

struct Renderer::Impl {
  GLuint mesh_prog = 0, line_prog = 0, overlay_prog = 0, oit_prog = 0;
  // weighted blended transparency: accumulation (RGB sum, revealage in A) and weight sum,
  // single-sampled, grown to the largest viewport drawn
  GLuint oit_fbo = 0, oit_accum = 0, oit_weight = 0, oit_vao = 0;
  int oit_w = 0, oit_h = 0;
  void ensure_oit(int w, int h);
  // mesh
  const SimplicialComplex* mesh = nullptr;
  int N = 3, K = 2, blocks = 1;
  bool cpu_path = false;
  GLuint vao = 0, pos_vbo = 0, tan_vbo = 0, col_vbo = 0, tri_ebo = 0, edge_ebo = 0;
  GLuint simplex_tbo = 0, simplex_tex = 0;
  GLsizei tri_count = 0, edge_count = 0;  // index counts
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
  bool vertex_colors = false, simplex_colors = false, tangents = false;
  std::vector<double> tangent_ambient;  // CPU path: 2 × N per vertex
  // lines
  LineSet paths, trail;
  std::vector<Polyline> path_lines;  // as given, for paths_svg
  // overlay (x, y, r, g, b, a, u, v per vertex; u < 0 = solid)
  GLuint ovao = 0, ovbo = 0;
  std::vector<float> overlay;
  // text: the glyph atlas, loaded on first use; bitmap font when it cannot be
  GlyphAtlas font;
  GLuint glyph_tex = 0;
  bool font_tried = false;
  bool ensure_font();

  void upload_tangents();
  void upload_lines(LineSet& ls, const std::vector<Polyline>& lines, const Vec& center);
  void set_frame_uniforms(GLuint prog, const ViewFrame& f, const Camera& cam, const Vec& center,
                          int blocks_used, bool identity);
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  const std::string frag_head = std::string("#version 330 core\n") + glsl::kColormap;
  m.mesh_prog = link(std::string(glsl::kPrelude) + glsl::kMeshVS, glsl::kMeshGS,
                     frag_head + glsl::kMeshFS, "mesh");
  m.line_prog = link(std::string(glsl::kPrelude) + glsl::kLineVS, glsl::kLineGS,
                     frag_head + glsl::kLineFS, "lines");
  m.overlay_prog = link(glsl::kOverlayVS, "", glsl::kOverlayFS, "overlay");
  m.oit_prog = link(glsl::kOitVS, "", glsl::kOitFS, "transparency composite");
  glGenVertexArrays(1, &m.oit_vao);
  glGenVertexArrays(1, &m.ovao);
  glGenBuffers(1, &m.ovbo);
  glBindVertexArray(m.ovao);
  glBindBuffer(GL_ARRAY_BUFFER, m.ovbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 32, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 32, reinterpret_cast<void*>(8));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 32, reinterpret_cast<void*>(24));
  glBindVertexArray(0);
  center_ = Vec::Zero(3);
}

Renderer::~Renderer() {
  auto& m = *impl_;
  GLuint bufs[] = {m.pos_vbo,     m.tan_vbo,   m.col_vbo,   m.tri_ebo,   m.edge_ebo,
                   m.simplex_tbo, m.ovbo,      m.paths.vbo, m.paths.cbo, m.paths.ebo,
                   m.trail.vbo,   m.trail.cbo, m.trail.ebo, m.lod_ebo,   m.near_ebo};
  glDeleteBuffers(GLsizei(std::size(bufs)), bufs);
  GLuint vaos[] = {m.vao, m.ovao, m.paths.vao, m.trail.vao, m.oit_vao};
  glDeleteVertexArrays(5, vaos);
  GLuint texs[] = {m.oit_accum, m.oit_weight};
  if (m.oit_fbo) glDeleteTextures(2, texs), glDeleteFramebuffers(1, &m.oit_fbo);
  glDeleteProgram(m.oit_prog);
  if (m.simplex_tex) glDeleteTextures(1, &m.simplex_tex);
  if (m.glyph_tex) glDeleteTextures(1, &m.glyph_tex);
  glDeleteProgram(m.mesh_prog);
  glDeleteProgram(m.line_prog);
  glDeleteProgram(m.overlay_prog);
}

void Renderer::Impl::ensure_oit(int w, int h) {
  if (oit_fbo && w <= oit_w && h <= oit_h) return;
  oit_w = std::max(w, oit_w), oit_h = std::max(h, oit_h);
  if (!oit_fbo) {
    glGenFramebuffers(1, &oit_fbo);
    glGenTextures(1, &oit_accum);
    glGenTextures(1, &oit_weight);
  }
  const GLenum formats[2] = {GL_RGBA16F, GL_R16F};
  const GLuint texs[2] = {oit_accum, oit_weight};
  GLint prev = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &prev);
  glBindFramebuffer(GL_FRAMEBUFFER, oit_fbo);
  for (int i = 0; i < 2; ++i) {
    glBindTexture(GL_TEXTURE_2D, texs[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(formats[i]), oit_w, oit_h, 0, i ? GL_RED : GL_RGBA,
                 GL_FLOAT, nullptr);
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
    throw Error(
        fmt::format("transparency targets {}x{} (RGBA16F + R16F) are incomplete", oit_w, oit_h));
}

bool Renderer::has_mesh() const {
  return impl_->mesh != nullptr;
}

// Decimated triangles for interaction: every k-th simplex (all its triangles, so K = 3 keeps
// whole tetrahedra and per-simplex colours stay indexable: simplex = (primitive / div) · k),
// with k the smallest stride that meets the budget. Uploaded through GL_COPY_WRITE_BUFFER so
// the mesh VAO's element binding is untouched.
void Renderer::Impl::build_lod() {
  lod_count = 0;
  lod_stride = 1;
  if (!mesh || K < 2 || budget == 0) return;
  const size_t per_simplex = K == 3 ? 4 : 1;
  const size_t ns = size_t(mesh->num_simplices());
  const size_t total = ns * per_simplex;
  if (total <= budget) return;
  const size_t k = (total + budget - 1) / budget;
  const int tri_verts = int(per_simplex) * 3;
  std::vector<GLuint> idx;
  idx.reserve((ns / k + 1) * size_t(tri_verts));
  const int f[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (size_t s = 0; s < ns; s += k) {
    auto t = mesh->simplex(Index(s));
    if (K == 2) {
      for (int i = 0; i < 3; ++i) idx.push_back(GLuint(t[i]));
    } else {
      for (auto& fv : f)
        for (int i : fv) idx.push_back(GLuint(t[i]));
    }
  }
  lod_count = upload_indices(lod_ebo, idx, GL_STATIC_DRAW);
  lod_stride = int(k);
}

void Renderer::Impl::select_near(const ViewFrame& f, const Vec& center, double fade) {
  // View distance in the shader: |rows 0..3 of R (V − P)|; for a point x of a tet with centre c
  // and radius r it is >= |R4 (c − P)| − r, so a tet is drawn when that bound is below fade.
  const int rows = std::min(4, N);
  const Mat r4 = f.rotation.topRows(rows);
  const Vec p = f.origin - center;
  const Index nt = mesh->num_simplices();
  near_idx.clear();
  const int fv[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (Index t = 0; t < nt; ++t) {
    const Eigen::Map<const Vec> c(&tet_center[size_t(t) * N], N);
    if ((r4 * (c - p)).norm() - tet_radius[size_t(t)] >= fade) continue;
    auto tv = mesh->simplex(t);
    for (auto& face : fv)
      for (int i : face) near_idx.push_back(GLuint(tv[i]));
  }
  near_count = upload_indices(near_ebo, near_idx, GL_STREAM_DRAW);
}

void Renderer::set_triangle_budget(size_t triangles) {
  impl_->budget = triangles;
  impl_->build_lod();
}
size_t Renderer::triangle_budget() const {
  return impl_->budget;
}
size_t Renderer::drawn_triangles(bool reduced) const {
  const auto& m = *impl_;
  return size_t(reduced && m.lod_count ? m.lod_count : m.tri_count) / 3;
}

bool software_gl() {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!r) return false;
  const std::string s(r);
  return s.find("llvmpipe") != std::string::npos || s.find("softpipe") != std::string::npos ||
         s.find("swrast") != std::string::npos;
}

void Renderer::set_mesh(const SimplicialComplex& c) {
  set_mesh(c, bounding_sphere(c));
}

void Renderer::set_mesh(const SimplicialComplex& c, const BoundingSphere& bounds) {
  auto& m = *impl_;
  m.mesh = &c;
  m.N = c.ambient_dimension();
  m.K = c.simplex_dimension();
  m.cpu_path = blocks_for(m.N) > kMaxGpuBlocks;
  m.blocks = m.cpu_path ? 1 : blocks_for(m.N);
  m.tangents = false;
  m.tangent_ambient.clear();
  const Index nv = c.num_vertices();
  center_ = bounds.center;
  radius_ = bounds.radius;
  if (!m.vao) {
    glGenVertexArrays(1, &m.vao);
    GLuint b[5];
    glGenBuffers(5, b);
    m.pos_vbo = b[0], m.tan_vbo = b[1], m.col_vbo = b[2], m.tri_ebo = b[3], m.edge_ebo = b[4];
  }
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.pos_vbo);
  if (m.cpu_path) {
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(nv) * 16, nullptr, GL_STREAM_DRAW);
  } else {
    auto data = pack(c.positions().data(), nv, m.N, m.blocks, center_, true);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
  }
  bind_blocks(m.pos_vbo, 0, m.blocks);
  bind_blocks(m.tan_vbo, 4, 0);
  bind_blocks(m.tan_vbo, 8, 0);
  m.vertex_colors = c.vertex_colors().size() == size_t(nv) * 4 && nv > 0;
  if (m.vertex_colors) {
    glBindBuffer(GL_ARRAY_BUFFER, m.col_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(c.vertex_colors().size() * sizeof(float)),
                 c.vertex_colors().data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(12);
    glVertexAttribPointer(12, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
  } else {
    glDisableVertexAttribArray(12);
    glVertexAttrib4f(12, 1, 1, 1, 1);
  }
  // Triangles: the surface itself (K=2) or the four faces of every tetrahedron (K=3).
  const Index ns = c.num_simplices();
  std::vector<GLuint> tris;
  if (m.K == 2) {
    tris.assign(c.simplices().begin(), c.simplices().end());
  } else if (m.K == 3) {
    tris.reserve(size_t(ns) * 12);
    for (Index s = 0; s < ns; ++s) {
      auto t = c.simplex(s);
      const int f[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
      for (auto& fv : f)
        for (int k : fv) tris.push_back(GLuint(t[k]));
    }
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.tri_ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(tris.size() * 4), tris.data(), GL_STATIC_DRAW);
  m.tri_count = GLsizei(tris.size());
  m.build_lod();
  m.tet_center.clear();
  m.tet_radius.clear();
  if (m.K == 3) {
    m.tet_center.resize(size_t(ns) * m.N);
    m.tet_radius.resize(size_t(ns));
    for (Index t = 0; t < ns; ++t) {
      auto tv = c.simplex(t);
      Vec cc = Vec::Zero(m.N);
      for (int i = 0; i < 4; ++i) cc += c.position(tv[i]);
      cc /= 4.0;
      double rr = 0;
      for (int i = 0; i < 4; ++i) rr = std::max(rr, (c.position(tv[i]) - cc).norm());
      cc -= center_;
      std::copy(cc.data(), cc.data() + m.N, &m.tet_center[size_t(t) * m.N]);
      m.tet_radius[size_t(t)] = rr;
    }
  }
  glBindVertexArray(m.vao);
  // Edges: the curve's segments in order (K=1, so segment s is at 2s), else unique edges.
  std::vector<GLuint> edges;
  if (m.K == 1) {
    edges.assign(c.simplices().begin(), c.simplices().end());
  } else {
    std::vector<std::uint64_t> keys;
    keys.reserve(size_t(ns) * (m.K == 2 ? 3 : 6));
    for (Index s = 0; s < ns; ++s) {
      auto t = c.simplex(s);
      for (int i = 0; i <= m.K; ++i)
        for (int j = i + 1; j <= m.K; ++j) {
          std::uint64_t a = std::uint32_t(t[i]), b = std::uint32_t(t[j]);
          keys.push_back(a < b ? (a << 32 | b) : (b << 32 | a));
        }
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    edges.reserve(keys.size() * 2);
    for (auto k : keys) edges.push_back(GLuint(k >> 32)), edges.push_back(GLuint(k & 0xFFFFFFFFu));
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.edge_ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(edges.size() * 4), edges.data(), GL_STATIC_DRAW);
  m.edge_count = GLsizei(edges.size());
  glBindVertexArray(0);
  // Per-simplex colours through a buffer texture indexed by gl_PrimitiveID.
  m.simplex_colors = c.simplex_colors().size() == size_t(ns) * 4 && ns > 0 && m.K >= 2;
  if (m.simplex_colors) {
    if (!m.simplex_tbo) glGenBuffers(1, &m.simplex_tbo), glGenTextures(1, &m.simplex_tex);
    glBindBuffer(GL_TEXTURE_BUFFER, m.simplex_tbo);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(c.simplex_colors().size() * sizeof(float)),
                 c.simplex_colors().data(), GL_STATIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, m.simplex_tex);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, m.simplex_tbo);
  }
}

void Renderer::Impl::upload_tangents() {
  if (tangents || !mesh || K != 2) return;
  const auto& c = *mesh;
  const Index nv = c.num_vertices(), ns = c.num_simplices();
  // Tangent plane per vertex (§4 smooth control uses the same construction): in R^3 from the
  // angle-weighted vertex normal; in R^N from the angle-weighted sum of the incident faces'
  // plane projectors, keeping its top two eigenvectors.
  std::vector<double> tan(size_t(nv) * 2 * N, 0.0);
  if (N == 3) {
    std::vector<Vec3> nrm(nv, Vec3::Zero());
    for (Index s = 0; s < ns; ++s) {
      auto t = c.simplex(s);
      Vec3 p[3] = {c.position(t[0]), c.position(t[1]), c.position(t[2])};
      Vec3 fn = (p[1] - p[0]).cross(p[2] - p[0]);
      if (fn.squaredNorm() <= 0) continue;
      fn.normalize();
      for (int k = 0; k < 3; ++k) {
        Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
        double ang = std::atan2(a.cross(b).norm(), a.dot(b));
        // Consistent sign per face is impossible on one-sided surfaces; orient each face's
        // normal against the running sum so opposite orientations do not cancel.
        nrm[t[k]] += (nrm[t[k]].dot(fn) < 0 ? -ang : ang) * fn;
      }
    }
    for (Index v = 0; v < nv; ++v) {
      Vec3 n = nrm[v].squaredNorm() > 0 ? nrm[v].normalized() : Vec3(0, 0, 1);
      Vec3 a = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
      Vec3 u = (a - a.dot(n) * n).normalized(), w = n.cross(u);
      for (int k = 0; k < 3; ++k) tan[size_t(v) * 6 + k] = u[k], tan[size_t(v) * 6 + 3 + k] = w[k];
    }
  } else {
    std::vector<Index> off(nv + 1, 0), inc(size_t(ns) * 3);
    for (Index s = 0; s < ns; ++s)
      for (Index v : c.simplex(s)) ++off[v + 1];
    std::partial_sum(off.begin(), off.end(), off.begin());
    std::vector<Index> fill(off.begin(), off.end() - 1);
    for (Index s = 0; s < ns; ++s)
      for (Index v : c.simplex(s)) inc[fill[v]++] = s;
    Mat P(N, N);
    for (Index v = 0; v < nv; ++v) {
      P.setZero();
      for (Index k = off[v]; k < off[v + 1]; ++k) {
        auto t = c.simplex(inc[k]);
        int lv = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        Vec a = c.position(t[(lv + 1) % 3]) - c.position(v),
            b = c.position(t[(lv + 2) % 3]) - c.position(v);
        double la = a.norm(), lb = b.norm();
        if (la <= 0 || lb <= 0) continue;
        Vec e1 = a / la, e2 = b - b.dot(e1) * e1;
        if (e2.norm() <= 0) continue;
        e2.normalize();
        double ang = std::acos(std::clamp(a.dot(b) / (la * lb), -1.0, 1.0));
        P += ang * (e1 * e1.transpose() + e2 * e2.transpose());
      }
      Eigen::SelfAdjointEigenSolver<Mat> es(P);
      Vec u = es.eigenvectors().col(N - 1), w = es.eigenvectors().col(N - 2);
      for (int k = 0; k < N; ++k)
        tan[size_t(v) * 2 * N + k] = u[k], tan[size_t(v) * 2 * N + N + k] = w[k];
    }
  }
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, tan_vbo);
  if (cpu_path) {
    tangent_ambient = std::move(tan);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(nv) * 32, nullptr, GL_STREAM_DRAW);
    bind_blocks(tan_vbo, 4, 1, 0, 2);
    bind_blocks(tan_vbo, 8, 1, 4, 2);
  } else {
    // Layout per vertex: U blocks then V blocks (2·blocks vec4).
    std::vector<float> data(size_t(nv) * blocks * 8, 0.0f);
    for (Index v = 0; v < nv; ++v)
      for (int k = 0; k < N; ++k) {
        data[size_t(v) * blocks * 8 + k] = float(tan[size_t(v) * 2 * N + k]);
        data[size_t(v) * blocks * 8 + blocks * 4 + k] = float(tan[size_t(v) * 2 * N + N + k]);
      }
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    bind_blocks(tan_vbo, 4, blocks, 0, 2 * blocks);
    bind_blocks(tan_vbo, 8, blocks, size_t(blocks) * 4, 2 * blocks);
  }
  glBindVertexArray(0);
  tangents = true;
}

void Renderer::Impl::upload_lines(LineSet& ls, const std::vector<Polyline>& lines,
                                  const Vec& center) {
  if (!ls.vao) {
    glGenVertexArrays(1, &ls.vao);
    GLuint b[3];
    glGenBuffers(3, b);
    ls.vbo = b[0], ls.cbo = b[1], ls.ebo = b[2];
  }
  ls.N = lines.empty() ? (mesh ? N : 3) : lines.front().dimension;
  for (auto& l : lines)
    if (l.dimension != ls.N)
      throw ArgumentError(fmt::format("paths of mixed dimension ({} and {})", ls.N, l.dimension));
  const bool cpu = blocks_for(ls.N) > kMaxGpuBlocks;
  ls.blocks = cpu ? 1 : blocks_for(ls.N);
  ls.ambient.clear();
  std::vector<float> col;
  std::vector<GLuint> idx;
  GLuint base = 0;
  for (auto& l : lines) {
    const size_t n = l.size();
    if (n < 2) continue;
    ls.ambient.insert(ls.ambient.end(), l.points.begin(), l.points.begin() + n * ls.N);
    for (size_t i = 0; i < n; ++i) {
      col.insert(col.end(), l.color.begin(), l.color.end());
      idx.push_back(base + GLuint(i));
    }
    idx.push_back(kRestart);
    base += GLuint(n);
  }
  ls.npts = base;
  glBindVertexArray(ls.vao);
  glBindBuffer(GL_ARRAY_BUFFER, ls.vbo);
  Vec c = center.size() == ls.N ? center : Vec::Zero(ls.N);
  if (cpu) {
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(ls.npts) * 16, nullptr, GL_STREAM_DRAW);
  } else {
    auto data = pack(ls.ambient.data(), ls.npts, ls.N, ls.blocks, c, true);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
  }
  bind_blocks(ls.vbo, 0, ls.blocks);
  glBindBuffer(GL_ARRAY_BUFFER, ls.cbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(col.size() * sizeof(float)), col.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(12);
  glVertexAttribPointer(12, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ls.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * 4), idx.data(), GL_STATIC_DRAW);
  ls.count = GLsizei(idx.size());
  glBindVertexArray(0);
}

void Renderer::set_paths(const std::vector<Polyline>& paths) {
  impl_->path_lines = paths;
  const size_t n = paths.size();
  if (n > kDistinctPathColors)
    for (size_t i = 0; i < n; ++i) impl_->path_lines[i].color = path_index_color(i, n);
  impl_->upload_lines(impl_->paths, impl_->path_lines, center_);
}
size_t Renderer::path_count() const {
  return impl_->path_lines.size();
}
void Renderer::set_trail(const Polyline& trail) {
  impl_->upload_lines(impl_->trail, {trail}, center_);
}

void Renderer::Impl::set_frame_uniforms(GLuint prog, const ViewFrame& f, const Camera& cam,
                                        const Vec& center, int blocks_used, bool identity) {
  float rot[4][16] = {};
  float orig[4][4] = {};
  if (identity) {
    for (int i = 0; i < 4; ++i) rot[0][i * 4 + i] = 1.0f;
  } else {
    const int n = f.dimension();
    Vec o = f.origin - (center.size() == n ? center : Vec::Zero(n));
    for (int j = 0; j < blocks_used; ++j)
      for (int col = 0; col < 4; ++col) {
        const int k = 4 * j + col;
        if (k >= n) continue;
        orig[j][col] = float(o[k]);
        for (int row = 0; row < std::min(n, 4); ++row)
          rot[j][col * 4 + row] = float(f.rotation(row, k));
      }
  }
  glUniformMatrix4fv(glGetUniformLocation(prog, "uRot"), 4, GL_FALSE, &rot[0][0]);
  glUniform4fv(glGetUniformLocation(prog, "uOrig"), 4, &orig[0][0]);
  glUniform1i(glGetUniformLocation(prog, "uBlocks"), identity ? 1 : blocks_used);
  glUniform1i(glGetUniformLocation(prog, "uPersp"), cam.perspective4 ? 1 : 0);
  glUniform1f(glGetUniformLocation(prog, "uEye4"), float(cam.eye4));
  Eigen::Matrix4f view = cam.view.cast<float>(), proj = cam.proj.cast<float>();
  glUniformMatrix4fv(glGetUniformLocation(prog, "uView"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(glGetUniformLocation(prog, "uProj"), 1, GL_FALSE, proj.data());
}

std::pair<double, double> Renderer::depth_range(const ViewFrame& f, const DrawOptions& d) const {
  if (d.depth_lo < d.depth_hi) return {d.depth_lo, d.depth_hi};
  const auto& m = *impl_;
  const int n = f.dimension();
  if (n < 4 || !m.mesh || m.N != n) return {-radius_, radius_};
  // w = row_3 · (V − P): the range of row_3 · V over the drawn points, shifted once.
  const Eigen::RowVectorXd w = f.rotation.row(3);
  double lo = 1e300, hi = -1e300;
  const double* pos = m.mesh->positions().data();
  const Index nv = m.mesh->num_vertices();
  for (Index i = 0; i < nv; ++i) {
    const double x = w * Eigen::Map<const Vec>(pos + size_t(i) * n, n);
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (d.paths && m.paths.N == n)
    for (size_t i = 0; i < m.paths.npts; ++i) {
      const double x = w * Eigen::Map<const Vec>(&m.paths.ambient[i * n], n);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
  if (lo > hi) return {-radius_, radius_};
  const double shift = w * f.origin;
  lo -= shift, hi -= shift;
  // A flat w (a surface lying in a hyperplane) still needs a non-empty range.
  const double pad = std::max(1e-9 * radius_, 0.0);
  if (hi - lo < 2 * pad) lo -= pad, hi += pad;
  return {lo, hi};
}

double Renderer::fit_distance(const SceneState& s, const ViewOptions& v, double aspect,
                              double margin) const {
  const auto& m = *impl_;
  const Camera cam = make_camera(v, radius_, aspect);
  const double t = std::tan(std::clamp(v.fov_deg, 1.0, 170.0) * M_PI / 360.0);
  const double k = 1.0 - std::clamp(margin, 0.0, 0.9);
  // The view centre moved by shift leaves 1 − |shift| of the half-image on its short side.
  const double ty = t * k * (1 - std::min(std::abs(v.shift_y), 0.9)),
               tx = t * std::max(aspect, 1e-6) * k * (1 - std::min(std::abs(v.shift_x), 0.9));
  const double dist = std::max(v.distance, 0.01) * radius_;
  // In eye coordinates a point (x, y, z) is inside the frustum at camera distance D' = D + δ
  // when |x| <= tx (δ − z) and |y| <= ty (δ − z) (the camera looks down −z).
  double need = -1e300;
  if (m.mesh && s.frame.dimension() == m.N)
    for (Index i = 0; i < m.mesh->num_vertices(); ++i) {
      const Vec4 q = project_to_volume(s.frame, cam, m.mesh->position(i));
      const Vec4 e = cam.view * Vec4(q[0], q[1], q[2], 1.0);
      need = std::max(need, e[2] + std::max(std::abs(e[0]) / tx, std::abs(e[1]) / ty));
    }
  if (need < -1e299) return v.distance;
  return std::max(dist + need, 0.05 * radius_) / radius_;
}

float Renderer::color_bar_width(const SceneState& s, const DrawOptions& d, int width, int height) {
  if (!(d.depth_color || d.paths_depth_color) || !d.color_bar || width < 120 || height < 120)
    return 0.0f;
  const auto [wlo, whi] = depth_range(s.frame, d);
  const float sc = std::max(1.0f, height / 500.0f);
  const BarLabels l = bar_labels(wlo, whi, radius_);
  const float label_w =
      l.constant ? text_width("all at " + l.middle, sc)
                 : std::max(text_width("far " + l.high, sc), text_width("near " + l.low, sc));
  return std::max(12.0f, width / 50.0f) + label_w + 24 * sc;
}

float Renderer::title_height(const DrawOptions& d, int height) const {
  if (d.title.empty()) return 0.0f;
  const float sc = std::max(1.0f, height / 600.0f);
  return 10 * sc + 1.4f * 13 * sc * 1.3f;
}

void Renderer::fit_view(const SceneState& s, ViewOptions& v, const DrawOptions& d, int width,
                        int height) {
  width = std::max(width, 1), height = std::max(height, 1);
  v.shift_x = -double(color_bar_width(s, d, width, height)) / width;
  v.shift_y = -double(title_height(d, height)) / height;
  v.distance = fit_distance(s, v, double(width) / height);
}

void Renderer::draw(const SceneState& s, const ViewOptions& v, const DrawOptions& d,
                    const Viewport& vp, int target_w, int target_h) {
  auto& m = *impl_;
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  if (d.clear) {
    glClearColor(d.background[0], d.background[1], d.background[2], d.background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  } else {
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  const Camera cam = make_camera(v, radius_, double(vp.width) / std::max(vp.height, 1));
  const auto [wlo, whi] = depth_range(s.frame, d);
  const ViewFrame& f = s.frame;
  const float ps =
      d.px_scale > 0 ? d.px_scale : std::max(1.0f, float(std::min(vp.width, vp.height)) / 768.0f);
  // Mesh units per pixel at the interest point: tubes are lifted toward the eye by their own
  // radius so they ride on the surface instead of cutting through it.
  const double unit_px = 2.0 * std::max(v.distance, 0.01) * radius_ *
                         std::tan(std::clamp(v.fov_deg, 1.0, 170.0) * M_PI / 360.0) /
                         std::max(vp.height, 1);
  float line_alpha = 1.0f;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  // Alpha composes as coverage (1 − (1−a)(1−b)), not as a colour: over an opaque background
  // every pixel stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_PRIMITIVE_RESTART);
  glPrimitiveRestartIndex(kRestart);
  glDisable(GL_CULL_FACE);

  const bool have = m.mesh && f.dimension() == m.N;
  if (have && m.cpu_path) {  // N > 16: first four view rows on the CPU (documented fallback)
    auto v4 =
        cpu_view4(m.mesh->positions().data(), m.mesh->num_vertices(), m.N, f.rotation, f.origin);
    glBindBuffer(GL_ARRAY_BUFFER, m.pos_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(v4.size() * 4), v4.data());
    if (d.shading == Shading::kSmooth) m.upload_tangents();
    if (m.tangents) {
      const Index nv = m.mesh->num_vertices();
      std::vector<float> t(size_t(nv) * 8, 0.0f);
      const Mat R4 = f.rotation.topRows(std::min(4, m.N));
      for (Index i = 0; i < nv; ++i)
        for (int h = 0; h < 2; ++h) {
          Eigen::Map<const Vec> tv(&m.tangent_ambient[(size_t(i) * 2 + h) * m.N], m.N);
          Vec r = R4 * tv;
          for (int k = 0; k < r.size(); ++k) t[size_t(i) * 8 + h * 4 + k] = float(r[k]);
        }
      glBindBuffer(GL_ARRAY_BUFFER, m.tan_vbo);
      glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(t.size() * 4), t.data());
    }
  }
  auto line_pass = [&](LineSet& ls, const Rgba& color, bool vertex_color, float width, bool tube,
                       bool depth, GLuint ebo_override, GLsizei count, const void* offset) {
    if (!count) return;
    glUseProgram(m.line_prog);
    bool ident = false;
    if (ebo_override == 0 && blocks_for(ls.N) > kMaxGpuBlocks && f.dimension() == ls.N) {
      auto v4 = cpu_view4(ls.ambient.data(), ls.npts, ls.N, f.rotation, f.origin);
      glBindBuffer(GL_ARRAY_BUFFER, ls.vbo);
      glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(v4.size() * 4), v4.data());
      ident = true;
    } else if (ebo_override) {
      ident = m.cpu_path;
    }
    m.set_frame_uniforms(m.line_prog, f, cam, center_, ebo_override ? m.blocks : ls.blocks, ident);
    glUniform2f(glGetUniformLocation(m.line_prog, "uViewportSize"), float(vp.width),
                float(vp.height));
    glUniform1f(glGetUniformLocation(m.line_prog, "uWidth"), width);
    glUniform1i(glGetUniformLocation(m.line_prog, "uTube"), tube ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.line_prog, "uDepthColor"), depth ? 1 : 0);
    glUniform2f(glGetUniformLocation(m.line_prog, "uDepthRange"), float(wlo), float(whi));
    glUniform4fv(glGetUniformLocation(m.line_prog, "uColor"), 1, color.data());
    glUniform1i(glGetUniformLocation(m.line_prog, "uVertexColor"), vertex_color ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.line_prog, "uColorMap"), int(d.colormap));
    glUniform1f(glGetUniformLocation(m.line_prog, "uAlpha"), line_alpha);
    glUniform1f(glGetUniformLocation(m.line_prog, "uLift"),
                d.surface && m.K >= 2 ? float(0.5 * width * unit_px) : 0.0f);
    if (ebo_override) {
      glBindVertexArray(m.vao);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_override);
      glDrawElements(GL_LINES, count, GL_UNSIGNED_INT, offset);
    } else {
      glBindVertexArray(ls.vao);
      glDrawElements(GL_LINE_STRIP, count, GL_UNSIGNED_INT, offset);
    }
    glBindVertexArray(0);
  };

  if (have && d.surface && m.K >= 2 && m.tri_count) {
    const bool smooth = d.shading == Shading::kSmooth && m.K == 2;
    if (smooth) m.upload_tangents();
    glUseProgram(m.mesh_prog);
    m.set_frame_uniforms(m.mesh_prog, f, cam, center_, m.blocks, m.cpu_path);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uSmooth"), smooth && m.tangents ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uDepthColor"), d.depth_color ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uColorMap"), int(d.colormap));
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uVertexColor"),
                d.mesh_colors && m.vertex_colors ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uSimplexColor"),
                d.mesh_colors && m.simplex_colors ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uPrimDiv"), m.K == 3 ? 4 : 1);
    // Near-walker selection (K = 3 walking views) unless per-simplex colours need the
    // primitive -> simplex map of the full or decimated buffers.
    const bool near = m.K == 3 && d.near_radius > 0 && !m.simplex_colors && !m.cpu_path;
    if (near) m.select_near(f, center_, double(d.near_radius) * radius_);
    const bool lod = !near && d.reduced && m.lod_count > 0;
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uPrimStride"), lod ? m.lod_stride : 1);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uSimplexColors"), 0);
    glUniform2f(glGetUniformLocation(m.mesh_prog, "uDepthRange"), float(wlo), float(whi));
    glUniform4fv(glGetUniformLocation(m.mesh_prog, "uColor"), 1, d.surface_color.data());
    const bool translucent = d.opacity < 1.0f || m.K == 3;
    glUniform1f(glGetUniformLocation(m.mesh_prog, "uOpacity"),
                m.K == 3 ? std::min(d.opacity, 0.35f) : d.opacity);
    glUniform1f(glGetUniformLocation(m.mesh_prog, "uFade"),
                m.K == 3 && d.near_radius > 0 ? float(d.near_radius * radius_) : 0.0f);
    if (m.simplex_colors) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_BUFFER, m.simplex_tex);
    }
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
    glDepthMask(translucent ? GL_FALSE : GL_TRUE);
    // Translucent sheets: weighted blended OIT into the side targets (the surface is the first
    // thing drawn, so no depth is needed there), composited once over the target.
    const bool oit = translucent && d.oit;
    GLint target = 0;
    if (oit) {
      glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
      m.ensure_oit(vp.width, vp.height);
      glBindFramebuffer(GL_FRAMEBUFFER, m.oit_fbo);
      glViewport(0, 0, vp.width, vp.height);
      glScissor(0, 0, vp.width, vp.height);
      const float zero[4] = {0, 0, 0, 1}, none[4] = {0, 0, 0, 0};
      glClearBufferfv(GL_COLOR, 0, zero);
      glClearBufferfv(GL_COLOR, 1, none);
      glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uOit"), 1);
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uOitDepth"),
                  float(std::max(v.distance, 0.01) * radius_));
    }
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, near ? m.near_ebo : lod ? m.lod_ebo : m.tri_ebo);
    glDrawElements(GL_TRIANGLES,
                   near  ? m.near_count
                   : lod ? m.lod_count
                         : m.tri_count,
                   GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.tri_ebo);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uOit"), 0);
    if (oit) {
      glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
      glViewport(vp.x, vp.y, vp.width, vp.height);
      glScissor(vp.x, vp.y, vp.width, vp.height);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glDisable(GL_DEPTH_TEST);
      glUseProgram(m.oit_prog);
      glActiveTexture(GL_TEXTURE2);
      glBindTexture(GL_TEXTURE_2D, m.oit_accum);
      glActiveTexture(GL_TEXTURE3);
      glBindTexture(GL_TEXTURE_2D, m.oit_weight);
      glUniform1i(glGetUniformLocation(m.oit_prog, "uAccum"), 2);
      glUniform1i(glGetUniformLocation(m.oit_prog, "uWeight"), 3);
      glUniform2i(glGetUniformLocation(m.oit_prog, "uOrigin"), vp.x, vp.y);
      glBindVertexArray(m.oit_vao);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindTexture(GL_TEXTURE_2D, 0);
      glActiveTexture(GL_TEXTURE2);
      glBindTexture(GL_TEXTURE_2D, 0);
      glActiveTexture(GL_TEXTURE0);
      glEnable(GL_DEPTH_TEST);
      glUseProgram(m.mesh_prog);
      glBindVertexArray(m.vao);
    }
    if (d.highlight_face && s.face >= 0 && s.face < m.mesh->num_simplices()) {
      const GLsizei per = m.K == 3 ? 12 : 3;
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uDepthColor"), 0);
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uVertexColor"), 0);
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uSimplexColor"), 0);
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uFade"), 0.0f);
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uOpacity"), m.K == 3 ? 0.45f : 1.0f);
      glUniform4fv(glGetUniformLocation(m.mesh_prog, "uColor"), 1, d.highlight_color.data());
      glPolygonOffset(0.5f, 1.0f);
      glDrawElements(GL_TRIANGLES, per, GL_UNSIGNED_INT,
                     reinterpret_cast<void*>(size_t(s.face) * per * 4));
    }
    glBindVertexArray(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
  }
  const bool face_ok = d.highlight_face && s.face >= 0 && have && s.face < m.mesh->num_simplices();
  auto curve_and_lines = [&] {
    if (have && m.K == 1 && d.surface)  // curves are drawn as lines
      line_pass(m.paths, d.curve_color, false, (d.line_px + 2.0f) * ps, true, d.depth_color,
                m.edge_ebo, m.edge_count, nullptr);
    if (have && m.K == 1 && face_ok)
      line_pass(m.paths, d.highlight_color, false, (d.line_px + 4.0f) * ps, true, false, m.edge_ebo,
                2, reinterpret_cast<void*>(size_t(s.face) * 8));
  };
  auto family_and_trail = [&] {
    if (d.paths && m.paths.count && m.paths.N == f.dimension())
      line_pass(m.paths, {1, 1, 1, 1}, true, (d.tubes ? d.tube_px : d.line_px) * ps, d.tubes,
                d.paths_depth_color, 0, m.paths.count, nullptr);
    if (d.trail && m.trail.count && m.trail.N == f.dimension())
      line_pass(m.trail, d.trail_color, false, (d.line_px + 1.5f) * ps, true, false, 0,
                m.trail.count, nullptr);
  };
  curve_and_lines();
  if (have && d.wireframe && m.K >= 2 && !(d.reduced && m.lod_count > 0))
    line_pass(m.paths, d.wire_color, false, 1.0f * ps, false, false, m.edge_ebo, m.edge_count,
              nullptr);
  family_and_trail();
  // X-ray: what the walker needs to see, drawn again only where something nearer hid it
  // (depth test GREATER against the finished depth buffer), dimmed.
  if (d.xray && have && d.surface) {
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    line_alpha = std::clamp(d.xray_alpha, 0.0f, 1.0f);
    if (m.K >= 2 && face_ok) {
      const GLsizei per = m.K == 3 ? 12 : 3;
      glUseProgram(m.mesh_prog);
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uOpacity"),
                  line_alpha * (m.K == 3 ? 0.45f : 1.0f));
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(0.5f, 1.0f);
      glBindVertexArray(m.vao);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.tri_ebo);
      glDrawElements(GL_TRIANGLES, per, GL_UNSIGNED_INT,
                     reinterpret_cast<void*>(size_t(s.face) * per * 4));
      glBindVertexArray(0);
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (m.K == 1) {
      if (face_ok)
        line_pass(m.paths, d.highlight_color, false, (d.line_px + 4.0f) * ps, true, false,
                  m.edge_ebo, 2, reinterpret_cast<void*>(size_t(s.face) * 8));
    }
    family_and_trail();
    line_alpha = 1.0f;
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
  }

  // 2D overlay: marker, colour bar, caption.
  glDisable(GL_DEPTH_TEST);
  if (d.marker) {
    Vec3 ndc;
    Vec p = s.marker_at_origin || s.marker_point.size() != f.dimension() ? Vec(f.origin)
                                                                         : s.marker_point;
    if (project_to_ndc(f, cam, p, ndc)) {
      const float cx = float((ndc.x() + 1) * 0.5 * vp.width),
                  cy = float((1 - ndc.y()) * 0.5 * vp.height);
      const float r = std::max(6.0f, std::min(vp.width, vp.height) / 60.0f);
      const float t = 1.5f * ps, o = 1.0f * ps;  // half thickness of the cross, white outline
      const Rgba& mc = d.marker_color;
      const Rgba white{1, 1, 1, 0.9f};
      overlay_rect(vp, cx - r - o, cy - t - o, 2 * (r + o), 2 * (t + o), white);
      overlay_rect(vp, cx - t - o, cy - r - o, 2 * (t + o), 2 * (r + o), white);
      overlay_rect(vp, cx - r, cy - t, 2 * r, 2 * t, mc);
      overlay_rect(vp, cx - t, cy - r, 2 * t, 2 * r, mc);
    }
  }
  if ((d.depth_color || d.paths_depth_color) && d.color_bar && vp.width >= 120 &&
      vp.height >= 120) {
    const float sc = std::max(1.0f, vp.height / 500.0f);
    // Labels rounded to what the range resolves; a constant range is one value.
    const BarLabels l = bar_labels(wlo, whi, radius_);
    const std::string far = "far " + l.high, near = "near " + l.low,
                      mid = l.constant ? "all at " + l.middle : l.middle;
    const float label_w =
        l.constant ? text_width(mid, sc) : std::max(text_width(far, sc), text_width(near, sc));
    const float bw = std::max(12.0f, vp.width / 50.0f), bh = vp.height * 0.45f;
    const float bx = vp.width - bw - label_w - 16 * sc,
                by = std::max(vp.height * 0.12f, title_height(d, vp.height) + 2.2f * 13 * sc);
    const int steps = 64;
    overlay_rect(vp, bx - 1, by - 1, bw + 2, bh + 2, {0.1f, 0.1f, 0.1f, 1});
    for (int i = 0; i < steps; ++i) {  // far at the top, near at the bottom
      Rgba c = depth_colormap(l.constant ? 0.5 : 1.0 - (i + 0.5) / steps, d.colormap);
      overlay_rect(vp, bx, by + bh * i / steps, bw, bh / steps + 0.5f, c);
    }
    const float th = 13 * sc;  // text height
    const bool dark =
        d.background[0] + d.background[1] + d.background[2] < 1.5f && d.background[3] > 0.5f;
    const Rgba ink = dark ? Rgba{0.92f, 0.92f, 0.92f, 1} : Rgba{0.1f, 0.1f, 0.1f, 1};
    overlay_text(vp, bx + bw - text_width("4D depth w", sc), by - 1.6f * th, "4D depth w", ink, sc);
    for (float yy : {by, by + 0.5f * bh, by + bh})  // ticks at far, middle, near
      if (!l.constant || yy == by + 0.5f * bh)
        overlay_rect(vp, bx + bw, yy - 0.5f * sc, 5 * sc, sc, ink);
    if (!l.constant) overlay_text(vp, bx + bw + 7 * sc, by - 0.5f * th, far, ink, sc);
    overlay_text(vp, bx + bw + 7 * sc, by + 0.5f * bh - 0.5f * th, mid, ink, sc);
    if (!l.constant) overlay_text(vp, bx + bw + 7 * sc, by + bh - 0.5f * th, near, ink, sc);
  }
  const size_t npaths = m.path_lines.size();
  if (d.paths && d.path_index_bar && !d.paths_depth_color && npaths > kDistinctPathColors &&
      m.paths.count && m.paths.N == f.dimension() && vp.width >= 120 && vp.height >= 120) {
    // Colour by index: one cell per path (the colours of the drawing), 0 left, n − 1 right.
    const float sc = std::max(1.0f, vp.height / 500.0f), th = 13 * sc;
    const float bw = std::min(vp.width * 0.28f, 220 * sc), bh = std::max(8.0f, 9 * sc);
    const float bx = 12 * sc, by = vp.height - 10 * sc - th * 1.2f - bh;
    const bool dark =
        d.background[0] + d.background[1] + d.background[2] < 1.5f && d.background[3] > 0.5f;
    const Rgba ink = dark ? Rgba{0.92f, 0.92f, 0.92f, 1} : Rgba{0.1f, 0.1f, 0.1f, 1};
    overlay_rect(vp, bx - 1, by - 1, bw + 2, bh + 2, {0.1f, 0.1f, 0.1f, 1});
    for (size_t i = 0; i < npaths; ++i)
      overlay_rect(vp, bx + bw * float(i) / float(npaths), by, bw / float(npaths) + 0.5f, bh,
                   m.path_lines[i].color);
    overlay_text(vp, bx, by - 1.3f * th, "path index", ink, sc);
    const std::string last = fmt::format("{}", npaths - 1);
    overlay_text(vp, bx, by + bh + 0.15f * th, "0", ink, sc);
    overlay_text(vp, bx + bw - text_width(last, sc), by + bh + 0.15f * th, last, ink, sc);
  }
  if (!d.title.empty()) {
    const float sc = std::max(1.0f, vp.height / 600.0f);
    const bool dark =
        d.background[0] + d.background[1] + d.background[2] < 1.5f && d.background[3] > 0.5f;
    overlay_text(vp, 12 * sc, 10 * sc, d.title,
                 dark ? Rgba{0.92f, 0.92f, 0.92f, 1} : Rgba{0.1f, 0.1f, 0.1f, 1}, sc * 1.4f);
  }
  flush_overlay(vp);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  (void)target_w;
  (void)target_h;
}

Image Renderer::render_image(const SceneState& s, const ViewOptions& v, const DrawOptions& d,
                             int width, int height) {
  Framebuffer fb(width, height, 4);
  fb.bind();
  draw(s, v, d, {0, 0, width, height}, width, height);
  Image img = fb.read();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (d.background[3] < 1.0f) {  // blended colour is premultiplied; PNG stores straight alpha
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
      const int a = img.rgba[i + 3];
      if (a == 0 || a == 255) continue;
      for (int k = 0; k < 3; ++k)
        img.rgba[i + k] = std::uint8_t(std::min(255, (img.rgba[i + k] * 255 + a / 2) / a));
    }
  } else {
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  }
  return img;
}

void Renderer::overlay_rect(const Viewport&, float x, float y, float w, float h, const Rgba& c) {
  const float q[6][2] = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y}, {x + w, y + h}, {x, y + h}};
  for (auto& p : q)
    impl_->overlay.insert(impl_->overlay.end(), {p[0], p[1], c[0], c[1], c[2], c[3], -1.0f, 0.0f});
}

bool Renderer::Impl::ensure_font() {
  if (!font_tried) {
    font_tried = true;
    const std::string path = font_file();
    if (font.load(path)) {
      glGenTextures(1, &glyph_tex);
      glBindTexture(GL_TEXTURE_2D, glyph_tex);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, GlyphAtlas::kSide, GlyphAtlas::kSide, 0, GL_RED,
                   GL_UNSIGNED_BYTE, font.pixels().data());
      glGenerateMipmap(GL_TEXTURE_2D);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glBindTexture(GL_TEXTURE_2D, 0);
    } else {
      static bool warned = false;  // once per process, however many renderers
      if (!warned)
        std::fprintf(stderr, "spacewalk: warning: %s; text uses the built-in bitmap font\n",
                     font.error().c_str());
      warned = true;
    }
  }
  return font.ok();
}

float Renderer::text_width(const std::string& text, float scale) {
  if (impl_->ensure_font()) return impl_->font.width(text, 13.0f * scale);
  return float(stb_easy_font_width(const_cast<char*>(text.c_str()))) * scale;
}

void Renderer::overlay_text(const Viewport&, float x, float y, const std::string& text,
                            const Rgba& c, float scale) {
  auto& o = impl_->overlay;
  if (impl_->ensure_font()) {
    for (const GlyphQuad& g : impl_->font.layout(text, x, y, 13.0f * scale)) {
      const float q[6][4] = {{g.x0, g.y0, g.u0, g.v0}, {g.x1, g.y0, g.u1, g.v0},
                             {g.x1, g.y1, g.u1, g.v1}, {g.x0, g.y0, g.u0, g.v0},
                             {g.x1, g.y1, g.u1, g.v1}, {g.x0, g.y1, g.u0, g.v1}};
      for (auto& p : q) o.insert(o.end(), {p[0], p[1], c[0], c[1], c[2], c[3], p[2], p[3]});
    }
    return;
  }
  // stb_easy_font emits quads (4 vertices of x, y, z, rgba8) at unit scale, ~7 px per line.
  static thread_local std::vector<char> buf(1 << 16);
  std::string t = text;
  for (char& ch : t)  // the font covers printable ASCII only
    if (ch != '\n' && (ch < 32 || ch > 126)) ch = '?';
  const int quads = stb_easy_font_print(0, 0, t.data(), nullptr, buf.data(), int(buf.size()));
  const float* f = reinterpret_cast<const float*>(buf.data());
  for (int q = 0; q < quads; ++q) {
    float px[4], py[4];
    for (int k = 0; k < 4; ++k) {
      px[k] = x + f[(q * 4 + k) * 4 + 0] * scale;
      py[k] = y + f[(q * 4 + k) * 4 + 1] * scale;
    }
    const int order[6] = {0, 1, 2, 0, 2, 3};
    for (int k : order) o.insert(o.end(), {px[k], py[k], c[0], c[1], c[2], c[3], -1.0f, 0.0f});
  }
}

void Renderer::flush_overlay(const Viewport& vp) {
  auto& m = *impl_;
  if (m.overlay.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glUseProgram(m.overlay_prog);
  glUniform2f(glGetUniformLocation(m.overlay_prog, "uViewportSize"), float(vp.width),
              float(vp.height));
  glUniform1i(glGetUniformLocation(m.overlay_prog, "uGlyphs"), 1);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, m.glyph_tex);
  glBindVertexArray(m.ovao);
  glBindBuffer(GL_ARRAY_BUFFER, m.ovbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.overlay.size() * sizeof(float)), m.overlay.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(m.overlay.size() / 8));
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  m.overlay.clear();
}

std::string Renderer::paths_svg(const SceneState& s, const ViewOptions& v, const DrawOptions& d,
                                int width, int height) const {
  width = std::max(width, 1), height = std::max(height, 1);
  const Camera cam = make_camera(v, radius_, double(width) / height);
  const float ps =
      d.px_scale > 0 ? d.px_scale : std::max(1.0f, float(std::min(width, height)) / 768.0f);
  const float stroke = (d.tubes ? d.tube_px : d.line_px) * ps;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">\n"
      "<clipPath id=\"image\"><rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\"/></clipPath>\n"
      "<g clip-path=\"url(#image)\" fill=\"none\" stroke-width=\"{2:.3g}\" "
      "stroke-linecap=\"round\" stroke-linejoin=\"round\">\n",
      width, height, stroke);
  const auto& f = s.frame;
  int index = 0;
  for (const Polyline& l : impl_->path_lines) {
    const int i = index++;
    if (l.dimension != f.dimension() || l.size() < 2) continue;
    auto c8 = [&](int k) { return int(std::lround(std::clamp(l.color[k], 0.0f, 1.0f) * 255)); };
    const std::string head = fmt::format(
        "<polyline data-path=\"{}\" stroke=\"rgb({},{},{})\" stroke-opacity=\"{:.3g}\" points=\"",
        i, c8(0), c8(1), c8(2), std::clamp(l.color[3], 0.0f, 1.0f));
    std::string pts;
    int n = 0;
    auto flush = [&] {
      if (n >= 2) out += head + pts + "\"/>\n";
      pts.clear();
      n = 0;
    };
    for (size_t k = 0; k < l.size(); ++k) {
      Vec3 ndc;
      const Eigen::Map<const Vec> p(&l.points[k * size_t(l.dimension)], l.dimension);
      if (!project_to_ndc(f, cam, p, ndc) || !ndc.allFinite()) {  // behind the camera: break
        flush();
        continue;
      }
      // Far outside the image the clip path hides the line; bound the numbers written.
      const double x = std::clamp((ndc.x() + 1) * 0.5 * width, -10.0 * width, 11.0 * width),
                   y = std::clamp((1 - ndc.y()) * 0.5 * height, -10.0 * height, 11.0 * height);
      pts += fmt::format("{}{:.2f},{:.2f}", n ? " " : "", x, y);
      ++n;
    }
    flush();
  }
  out += "</g>\n</svg>\n";
  return out;
}

bool Renderer::pick(const SceneState& s, const ViewOptions& v, const Viewport& vp, double px,
                    double py, Index& face, Vec& bary) const {
  const auto& m = *impl_;
  if (!m.mesh || m.K != 2 || s.frame.dimension() != m.N) return false;
  const Camera cam = make_camera(v, radius_, double(vp.width) / std::max(vp.height, 1));
  const double x = px / vp.width * 2 - 1, y = 1 - py / vp.height * 2;
  const Mat4 pv = cam.proj * cam.view;
  double best = 2.0;
  face = -1;
  const auto& c = *m.mesh;
  for (Index t = 0; t < c.num_simplices(); ++t) {
    auto tv = c.simplex(t);
    Vec2 sp[3];
    double cw[3], cz[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      Vec4 q = project_to_volume(s.frame, cam, c.position(tv[k]));
      Vec4 clip = pv * Vec4(q[0], q[1], q[2], 1.0);
      if (clip[3] <= 0) ok = false;
      sp[k] = clip.head<2>() / clip[3];
      cw[k] = clip[3];
      cz[k] = clip[2] / clip[3];
    }
    if (!ok) continue;
    const double det =
        (sp[1] - sp[0]).x() * (sp[2] - sp[0]).y() - (sp[1] - sp[0]).y() * (sp[2] - sp[0]).x();
    if (std::abs(det) < 1e-300) continue;
    const Vec2 d(x - sp[0].x(), y - sp[0].y());
    const double b1 = (d.x() * (sp[2] - sp[0]).y() - d.y() * (sp[2] - sp[0]).x()) / det;
    const double b2 = ((sp[1] - sp[0]).x() * d.y() - (sp[1] - sp[0]).y() * d.x()) / det;
    const double b0 = 1 - b1 - b2;
    if (b0 < 0 || b1 < 0 || b2 < 0) continue;
    const double z = b0 * cz[0] + b1 * cz[1] + b2 * cz[2];
    if (z < best) {
      best = z;
      face = t;
      // Screen barycentrics → the triangle's own (perspective-correct: divide by clip w).
      Vec3 pc(b0 / cw[0], b1 / cw[1], b2 / cw[2]);
      bary = pc / pc.sum();
    }
  }
  return face >= 0;
}

}  // namespace sw::render
