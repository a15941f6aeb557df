// Headless frame time of the renderer (EGL, offscreen) at 100k and 1M triangles: the mesh
// is uploaded once, each iteration sends a new view frame and draws + finishes one frame,
// as the viewer does while walking. On this machine class GL is Mesa llvmpipe (software);
// on a GPU the same benchmark measures the hardware (EGL device platform).
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <epoxy/gl.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

namespace {

std::unique_ptr<sw::render::Context> g_ctx;

// samples: MSAA of the target (the viewer uses 0 on software GL); reduced: draw the
// interaction level of detail (decimated to sw::render::kDefaultTriangleBudget triangles).
void frame_time(benchmark::State& state, const char* spec, bool smooth, bool depth,
                bool tubes_family, int samples = 4, bool reduced = false) {
  if (!g_ctx) {
    try {
      g_ctx = sw::render::make_headless_context();
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  auto mesh = sw::SimplicialComplex::build(sw::shapes::make_shape(spec));
  sw::render::Renderer r;
  r.set_mesh(mesh);
  const int w = 1280, h = 800;
  sw::render::Framebuffer fb(w, h, samples);
  sw::render::SceneState s;
  const int n = mesh.ambient_dimension();
  s.frame = sw::ViewFrame::identity(n);
  s.frame.origin = r.center();
  sw::render::DrawOptions d;
  d.shading = smooth ? sw::render::Shading::kSmooth : sw::render::Shading::kFlat;
  d.depth_color = depth;
  d.reduced = reduced;
  sw::render::ViewOptions v;
  double a = 0;
  fb.bind();
  r.draw(s, v, d, {0, 0, w, h});  // warm-up (shader compile, tangent upload)
  glFinish();
  for (auto _ : state) {
    a += 0.01;  // a new frame every iteration, as when walking
    s.frame.rotation = sw::Mat::Identity(n, n);
    s.frame.rotation(0, 0) = std::cos(a), s.frame.rotation(0, 1) = -std::sin(a);
    s.frame.rotation(1, 0) = std::sin(a), s.frame.rotation(1, 1) = std::cos(a);
    r.draw(s, v, d, {0, 0, w, h});
    glFinish();
  }
  state.counters["triangles"] = double(r.drawn_triangles(reduced));
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(g_ctx->description());
}

}  // namespace

// torus res=UxV gives 2·U·V triangles.
BENCHMARK_CAPTURE(frame_time, torus_100k_flat, "torus:res=250x200", false, false, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame_time, torus_100k_smooth, "torus:res=250x200", true, false, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame_time, torus_1M_flat, "torus:res=1000x500", false, false, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame_time, clifford_100k_depth, "clifford-torus:res=250x200", false, true, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The viewer's frame budget on software GL: MSAA off, then the decimated mesh while walking.
BENCHMARK_CAPTURE(frame_time, torus_100k_flat_nomsaa, "torus:res=250x200", false, false, false, 0,
                  false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame_time, torus_100k_flat_nomsaa_lod, "torus:res=250x200", false, false, false,
                  0, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame_time, torus_1M_flat_nomsaa_lod, "torus:res=1000x500", false, false, false,
                  0, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
