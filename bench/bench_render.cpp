// Headless frame time of the renderer (EGL, offscreen) at 100k, 1M and 10M triangles: the
// mesh is uploaded once, each iteration sends a new view frame and draws + finishes one
// frame, as the viewer does while walking; `_full` rows draw every triangle (detail_px 0),
// the others the far surface's level of detail. BM_RenderPicture: `spacewalk render` of the
// 1M and 10M tori as binary PLY (read + build + render_picture at the command's default
// size), against BM_ReadBuild, the load every command pays. On this machine class GL is
// Mesa llvmpipe (software); on a GPU the same benchmark measures the hardware (EGL device
// platform).
#include "bench_common.hpp"
#include "render_context.hpp"

#include <spacewalk/io/io.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/picture.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <epoxy/gl.h>
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

namespace {

using swbench::have_context;

// samples: MSAA of the target (the viewer uses 0 on software GL); reduced: draw the
// interaction level of detail (decimated to sw::render::kDefaultTriangleBudget triangles);
// detail: DrawOptions::detail_px (0: every triangle).
void frame_time(benchmark::State& state, const char* spec, bool smooth, bool depth,
                bool tubes_family, int samples = 4, bool reduced = false, float detail = 1.0f) {
  if (!have_context(state)) return;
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
  d.detail_px = detail;
  sw::render::ViewOptions v;
  double a = 0, drawn = 0;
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
    drawn += double(r.last_drawn_triangles());
  }
  state.counters["triangles"] = double(r.drawn_triangles(reduced));
  state.counters["drawn_per_frame"] = drawn / double(state.iterations());
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(swbench::render_context()->description());
}

const std::string& picture_spec(int which) {
  return which == 0 ? swbench::kTorus1M : swbench::kTorus10M;
}

// The load, or the load and the picture, of `spacewalk render FILE.ply -o OUT.png`; wall and
// calling-thread CPU (llvmpipe's fragment threads are not in the latter).
void picture_time(benchmark::State& state, bool picture) {
  if (picture && !have_context(state)) return;
  const std::string& file = swbench::mesh_file(picture_spec(int(state.range(0))), "ply");
  double cpu = 0, wall = 0, faces = 0;
  for (auto _ : state) {
    const double c0 = swbench::thread_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const auto mesh = sw::SimplicialComplex::build(sw::io::read_mesh(file));
    if (picture) {
      const auto pic = sw::render::render_picture(mesh, file, sw::render::PictureOptions{});
      benchmark::DoNotOptimize(pic.image.rgba.data());
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += swbench::thread_cpu_seconds() - c0;
    faces = double(mesh.num_simplices());
  }
  const double it = double(state.iterations());
  state.counters["wall_ms"] = 1e3 * wall / it;
  state.counters["cpu_ms"] = 1e3 * cpu / it;
  state.counters["faces"] = faces;
  state.SetLabel(state.range(0) == 0 ? "1M torus" : "10M torus");
}

void BM_ReadBuild(benchmark::State& state) {
  picture_time(state, false);
}

void BM_RenderPicture(benchmark::State& state) {
  picture_time(state, true);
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
// The far surface's level of detail against every triangle, at 1M and 10M (3162×1581).
BENCHMARK_CAPTURE(frame_time, torus_1M_flat_full, "torus:res=1000x500", false, false, false, 4,
                  false, 0.0f)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame_time, torus_10M_flat, "torus:res=3162x1581", false, false, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame_time, torus_10M_flat_full, "torus:res=3162x1581", false, false, false, 4,
                  false, 0.0f)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ReadBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_RenderPicture)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
