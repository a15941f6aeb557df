// The draw passes of a frame (renderer.hpp, draw and render_image): the surface (with
// order-independent transparency for translucent sheets), curves, wireframe, paths and trail,
// the x-ray pass, then the 2D overlay. Every pass draws corners with glDrawArrays that read
// their records from data textures (detail/shaders.hpp), but a flat surface without
// per-simplex colours, which is drawn through the element array of its vertices; the surface
// only from the chunks that reach into the view (culling.cpp). Layer::kFixed stops after the
// surface or curve, Layer::kWalker draws the passes after it.
#include <spacewalk/render/detail/gl_util.hpp>
#include <spacewalk/render/detail/renderer_impl.hpp>
#include <spacewalk/render/framebuffer.hpp>
#include <spacewalk/render/renderer.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace sw::render {
namespace {

/// A halo is this many times as wide as its line (draw.cpp's halo pass).
constexpr float kHaloWidth = 2.6f;

/// 4D visibility where 3D depths tie: the far end of the depth range is pushed back by this
/// many object radii in window depth, some fifty steps of a 24-bit depth buffer at a fitted
/// camera distance and far below any gap between sheets a picture could show.
constexpr double kTieDepth = 2e-3;

}  // namespace

using detail::blocks_for;
using detail::cpu_view4;
using detail::kMaxGpuBlocks;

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

void Renderer::Impl::bind_mesh_textures() {
  positions.bind(detail::kUnitPoints);
  tangent_tex.bind(detail::kUnitTangents);
  vertex_color_tex.bind(detail::kUnitColors);
  simplex_color_tex.bind(detail::kUnitSimplex);
}

void Renderer::Impl::draw_records(GLuint prog, detail::DataTexture& records, GLsizei first,
                                  GLsizei count, int corners) {
  if (count <= 0) return;
  records.bind(detail::kUnitRecords);
  glUniform1i(glGetUniformLocation(prog, "uFirst"), first);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, corners * count);
  glBindVertexArray(0);
}

void Renderer::Impl::draw_indexed(GLuint buffer, GLsizei first, GLsizei count) {
  if (count <= 0) return;
  glBindVertexArray(vao);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
  glDrawElements(GL_TRIANGLES, 3 * count, GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(size_t(first) * 3 * sizeof(std::uint32_t)));
  glBindVertexArray(0);
}

void Renderer::Impl::upload_cpu_view(const ViewFrame& f) {
  positions.upload(
      cpu_view4(mesh->positions().data(), mesh->num_vertices(), N, f.rotation, f.origin));
}

void Renderer::Impl::draw_silhouette(const ViewFrame& f, const Camera& cam, const Vec& center,
                                     const DrawOptions& d) {
  if (cpu_path) upload_cpu_view(f);
  glUseProgram(mesh_prog);
  set_frame_uniforms(mesh_prog, f, cam, center, blocks, cpu_path);
  bind_mesh_textures();
  glUniform1i(glGetUniformLocation(mesh_prog, "uFlat"), 1);
  glUniform1f(glGetUniformLocation(mesh_prog, "uTieW"), 0.0f);
  glUniform4fv(glGetUniformLocation(mesh_prog, "uColor"), 1, d.surface_color.data());
  glUniform1f(glGetUniformLocation(mesh_prog, "uOpacity"), 1.0f);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  if (K == 3) {
    select_outline(f, cam);
    draw_records(mesh_prog, outline_tris, 0, outline_count, 3);
  } else {
    glUniform1i(glGetUniformLocation(mesh_prog, "uIndexed"), 1);
    draw_indexed(tri_index, 0, tri_count);
    glUniform1i(glGetUniformLocation(mesh_prog, "uIndexed"), 0);
  }
  glUniform1i(glGetUniformLocation(mesh_prog, "uFlat"), 0);
  glDepthFunc(GL_LEQUAL);
}

void Renderer::draw(const SceneState& s, const ViewOptions& v, const DrawOptions& d,
                    const Viewport& vp) {
  auto& m = *impl_;
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  const bool fixed = d.layer != Layer::kWalker, walker = d.layer != Layer::kFixed;
  m.last_drawn = 0;
  if (fixed && d.clear) {  // the walker's layer goes over the fixed one, its depth included
    glClearColor(d.background[0], d.background[1], d.background[2], d.background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  } else if (fixed) {
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  const Camera cam = make_camera(v, radius_, double(vp.width) / std::max(vp.height, 1));
  const std::pair<double, double> range = depth_range(s.frame, d);
  const double wlo = range.first, whi = range.second;  // captured below (not a binding)
  const ViewFrame& f = s.frame;
  const float ps =
      d.px_scale > 0 ? d.px_scale : std::max(1.0f, float(std::min(vp.width, vp.height)) / 768.0f);
  // Mesh units per pixel at the interest point: tubes are lifted toward the eye by their own
  // radius so they ride on the surface instead of cutting through it.
  const double unit_px = 2.0 * std::max(v.distance, 0.01) * radius_ *
                         std::tan(std::clamp(v.fov_deg, 1.0, 170.0) * M_PI / 360.0) /
                         std::max(vp.height, 1);
  float line_alpha = 1.0f;
  float halo_push = 0.0f;  // > 0: the halo pass, pushed away from the eye by this much
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  // Alpha composes as coverage (1 − (1−a)(1−b)), not as a colour: over an opaque background
  // every pixel stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);

  const bool have = m.mesh && f.dimension() == m.N;
  if (d.silhouette) {
    if (have && m.K >= 2 && m.tri_count) m.draw_silhouette(f, cam, center_, d);
    glDisable(GL_SCISSOR_TEST);
    return;
  }
  if (have && m.cpu_path) {
    m.upload_cpu_view(f);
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
      m.tangent_tex.upload(t);
    }
  }
  // A line pass over the mesh's edges (mesh_edges) or over a set of polylines.
  auto line_pass = [&](detail::LineSet& ls, const Rgba& color, bool vertex_color, float width,
                       bool tube, bool depth, bool mesh_edges, GLsizei first, GLsizei count) {
    if (count <= 0) return;
    glUseProgram(m.line_prog);
    bool ident = false;
    if (mesh_edges) {
      ident = m.cpu_path;
      m.positions.bind(detail::kUnitPoints);
    } else {
      if (blocks_for(ls.N) > kMaxGpuBlocks && f.dimension() == ls.N) {
        ls.points.upload(cpu_view4(ls.ambient.data(), ls.npts, ls.N, f.rotation, f.origin));
        ident = true;
      }
      ls.points.bind(detail::kUnitPoints);
      ls.colors.bind(detail::kUnitColors);
    }
    m.set_frame_uniforms(m.line_prog, f, cam, center_, mesh_edges ? m.blocks : ls.blocks, ident);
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
    glUniform1f(glGetUniformLocation(m.line_prog, "uLift"), halo_push > 0 ? -halo_push
                                                            : d.surface && m.K >= 2
                                                                ? float(0.5 * width * unit_px)
                                                                : 0.0f);
    m.draw_records(m.line_prog, mesh_edges ? m.edges : ls.segs, first, count, 6);
  };

  if (have && d.surface && m.K >= 2 && m.tri_count) {
    const bool smooth = d.shading == Shading::kSmooth && m.K == 2;
    if (smooth) m.upload_tangents();
    glUseProgram(m.mesh_prog);
    m.set_frame_uniforms(m.mesh_prog, f, cam, center_, m.blocks, m.cpu_path);
    m.bind_mesh_textures();
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uSmooth"), smooth && m.tangents ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uDepthColor"), d.depth_color ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uColorMap"), int(d.colormap));
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uVertexColor"),
                d.mesh_colors && m.vertex_colors ? 1 : 0);
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uSimplexColor"),
                d.mesh_colors && m.simplex_colors ? 1 : 0);
    // Near-walker selection (K = 3 walking views); each record keeps its simplex, so
    // per-simplex colours hold in the full, decimated and near selections alike.
    const bool near = m.K == 3 && d.near_radius > 0 && !m.cpu_path;
    if (near && fixed) m.select_near(f, center_, double(d.near_radius) * radius_);
    const bool lod = !near && d.reduced && m.lod_count > 0;
    // A corner needs its triangle's record only for smooth shading (the triangle's side) and
    // per-simplex colours; otherwise the vertices are drawn through the element array.
    const bool indexed =
        m.K == 2 && !(smooth && m.tangents) && !(d.mesh_colors && m.simplex_colors);
    glUniform2f(glGetUniformLocation(m.mesh_prog, "uDepthRange"), float(wlo), float(whi));
    // Sheets the 3D projection lays on each other (a slice of a double cover, self-
    // intersections) tie in 3D depth: the one nearer the 4D eye is in front (detail/shaders.hpp).
    glUniform1f(glGetUniformLocation(m.mesh_prog, "uTieW"),
                m.N >= 4 ? float(kTieDepth * radius_) : 0.0f);
    glUniform4fv(glGetUniformLocation(m.mesh_prog, "uColor"), 1, d.surface_color.data());
    const bool translucent = d.opacity < 1.0f || m.K == 3;
    glUniform1f(glGetUniformLocation(m.mesh_prog, "uOpacity"),
                m.K == 3 ? std::min(d.opacity, 0.35f) : d.opacity);
    glUniform1f(glGetUniformLocation(m.mesh_prog, "uFade"),
                m.K == 3 && d.near_radius > 0 ? float(d.near_radius * radius_) : 0.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
    glDepthMask(translucent ? GL_FALSE : GL_TRUE);
    // Translucent sheets: weighted blended OIT into the side targets (the surface is the first
    // thing drawn, so no depth is needed there), composited once over the target; where the
    // context cannot render to half floats, blended in drawing order.
    const bool oit = fixed && translucent && d.oit && m.oit.available();
    if (oit) {
      m.oit.begin(vp);
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uOit"), 1);
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uOitDepth"),
                  float(std::max(v.distance, 0.01) * radius_));
    }
    if (fixed) {
      Impl::SurfaceRanges ranges;
      if (near)
        ranges.fine = {{0, m.near_count}};
      else if (lod)
        ranges.fine = {{0, m.lod_count}};
      else
        ranges = m.surface_ranges(f, cam, center_, vp, d.detail_px, d.cull);
      detail::DataTexture& records = near ? m.near_tris : lod ? m.lod_tris : m.tris;
      // Set once for every range (the decimated buffer has records only, and no coarse ranges).
      const bool by_vertex = indexed && !lod;
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uIndexed"), by_vertex ? 1 : 0);
      for (const auto& [first, count] : ranges.fine) {
        if (by_vertex)
          m.draw_indexed(m.tri_index, first, count);
        else
          m.draw_records(m.mesh_prog, records, first, count, 3);
        m.last_drawn += size_t(count);
      }
      for (const auto& [first, count] : ranges.coarse) {
        if (by_vertex)
          m.draw_indexed(m.coarse_index, first, count);
        else
          m.draw_records(m.mesh_prog, m.coarse_tris, first, count, 3);
        m.last_drawn += size_t(count);
      }
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uIndexed"), 0);
    }
    glUniform1i(glGetUniformLocation(m.mesh_prog, "uOit"), 0);
    if (oit) {
      m.oit.composite(vp);
      glUseProgram(m.mesh_prog);
    }
    if (walker && d.highlight_face && s.face >= 0 && s.face < m.mesh->num_simplices()) {
      const GLsizei per = m.K == 3 ? 4 : 1;
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uDepthColor"), 0);
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uVertexColor"), 0);
      glUniform1i(glGetUniformLocation(m.mesh_prog, "uSimplexColor"), 0);
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uFade"), 0.0f);
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uOpacity"), m.K == 3 ? 0.45f : 1.0f);
      glUniform4fv(glGetUniformLocation(m.mesh_prog, "uColor"), 1, d.highlight_color.data());
      glPolygonOffset(0.5f, 1.0f);
      m.draw_records(m.mesh_prog, m.tris, m.simplex_slot[size_t(s.face)] * per, per, 3);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
  }
  const bool face_ok = d.highlight_face && s.face >= 0 && have && s.face < m.mesh->num_simplices();
  // Halos, as in a knot diagram: a line first writes only depth, wider than itself and pushed
  // back by about its width, so that where a nearer line crosses a farther one in the picture
  // the farther one breaks off on both sides of it and over / under reads at a glance. Only
  // where no surface is drawn (a curve, or paths alone): a halo would cut into a surface.
  auto halo_pass = [&](detail::LineSet& ls, float width, bool mesh_edges, GLsizei count) {
    if (count <= 0) return;
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    halo_push = float(2.0 * width * unit_px);
    line_pass(ls, {0, 0, 0, 0}, false, width * kHaloWidth, false, false, mesh_edges, 0, count);
    halo_push = 0.0f;
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  };
  // A curve: a flat line, or with --tubes a wider, lit tube with a darker rim.
  const float curve_px = (d.tubes ? d.tube_px : d.line_px + 2.0f) * ps;
  const float path_px = (d.tubes ? d.tube_px : d.line_px) * ps;
  auto curve_and_lines = [&] {
    if (fixed && have && m.K == 1 && d.surface) {  // curves are drawn as lines
      halo_pass(m.paths, curve_px, true, m.edge_count);
      line_pass(m.paths, d.curve_color, false, curve_px, d.tubes, d.depth_color, true, 0,
                m.edge_count);
    }
    if (walker && have && m.K == 1 && face_ok)
      line_pass(m.paths, d.highlight_color, false, (d.line_px + 4.0f) * ps, true, false, true,
                GLsizei(s.face), 1);
  };
  auto family_and_trail = [&] {
    if (d.paths && m.paths.count && m.paths.N == f.dimension()) {
      if (!(have && d.surface && m.K >= 2) && line_alpha == 1.0f)
        halo_pass(m.paths, path_px, false, m.paths.count);
      line_pass(m.paths, {1, 1, 1, 1}, true, path_px, d.tubes, d.paths_depth_color, false, 0,
                m.paths.count);
    }
    if (d.trail && m.trail.count && m.trail.N == f.dimension())
      line_pass(m.trail, d.trail_color, false, (d.line_px + 1.5f) * ps, true, false, false, 0,
                m.trail.count);
  };
  curve_and_lines();
  if (!walker) {
    glDisable(GL_SCISSOR_TEST);
    return;
  }
  if (have && d.wireframe && m.K >= 2 && !(d.reduced && m.lod_count > 0)) {
    m.upload_edges();
    line_pass(m.paths, d.wire_color, false, 1.0f * ps, false, false, true, 0, m.edge_count);
  }
  family_and_trail();
  // X-ray: what the walker needs to see, drawn again only where something nearer hid it
  // (depth test GREATER against the finished depth buffer), dimmed.
  if (d.xray && have && d.surface) {
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    line_alpha = std::clamp(d.xray_alpha, 0.0f, 1.0f);
    if (m.K >= 2 && face_ok) {
      const GLsizei per = m.K == 3 ? 4 : 1;
      glUseProgram(m.mesh_prog);
      m.bind_mesh_textures();  // the line passes used the same units
      glUniform1f(glGetUniformLocation(m.mesh_prog, "uOpacity"),
                  line_alpha * (m.K == 3 ? 0.45f : 1.0f));
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(0.5f, 1.0f);
      m.draw_records(m.mesh_prog, m.tris, m.simplex_slot[size_t(s.face)] * per, per, 3);
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (m.K == 1 && face_ok)
      line_pass(m.paths, d.highlight_color, false, (d.line_px + 4.0f) * ps, true, false, true,
                GLsizei(s.face), 1);
    family_and_trail();
    line_alpha = 1.0f;
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
  }

  // 2D overlay: marker, colour bar, caption.
  glDisable(GL_DEPTH_TEST);
  if (d.marker) m.draw_marker(s, cam, d, vp, ps);
  if ((d.depth_color || d.paths_depth_color) && d.color_bar && vp.width >= 120 && vp.height >= 120)
    m.draw_color_bar(d, vp, wlo, whi, radius_, title_height(d, vp.height));
  if (d.paths && d.path_index_bar && !d.paths_depth_color &&
      m.path_lines.size() > kDistinctPathColors && m.paths.count && m.paths.N == f.dimension() &&
      vp.width >= 120 && vp.height >= 120)
    m.draw_path_index_bar(d, vp);
  if (!d.title.empty()) m.draw_title(d, vp);
  m.overlay.flush(vp);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
}

Image Renderer::render_image(const SceneState& s, const ViewOptions& v, const DrawOptions& d,
                             int width, int height) {
  Framebuffer fb(width, height, 4);
  fb.bind();
  draw(s, v, d, {0, 0, width, height});
  Image img = fb.read();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  detail::finish_image(img, d.background);
  return img;
}

void detail::finish_image(Image& img, const Rgba& background) {
  if (background[3] < 1.0f) {  // blended colour is premultiplied; PNG stores straight alpha
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
      const int a = img.rgba[i + 3];
      if (a == 0 || a == 255) continue;
      for (int k = 0; k < 3; ++k)
        img.rgba[i + k] = std::uint8_t(std::min(255, (img.rgba[i + k] * 255 + a / 2) / a));
    }
  } else {
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  }
}

}  // namespace sw::render
