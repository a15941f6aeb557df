// One frame of headless recording (`spacewalk walk`, app::HeadlessFrames) on the 100k-, 1M-
// and 10M-face tori at 800×600 (the command's default size, 4× MSAA): a walker step, the walking
// view and the inset drawn, the image read back. PNG encoding is timed apart (BM_EncodePng), as the
// command writes every frame. `drawn_per_frame`: the surface triangles a frame sends through
// the vertex stage (the walking view's chunks inside the view; the inset's surface is drawn
// once and reused).
#include <spacewalk/app/headless_frames.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>

#include <benchmark/benchmark.h>

#include "render_context.hpp"

#include <filesystem>
#include <memory>

namespace {

using swbench::have_context;

void BM_HeadlessWalkFrame(benchmark::State& state, const char* spec) {
  if (!have_context(state)) return;
  sw::app::Session s(spec);
  s.settings.anim_seconds = 0;
  sw::app::HeadlessFrames frames(s, 800, 600);
  frames.draw();  // warm-up: shader compile
  const auto before = frames.renderer().upload_stats();
  double drawn = 0;
  for (auto _ : state) {
    s.step(sw::Vec2(0.0, 0.01));  // as a script's `walk` line: one step per frame
    benchmark::DoNotOptimize(frames.draw());
    drawn += double(frames.drawn_triangles());
  }
  const auto after = frames.renderer().upload_stats();
  state.counters["triangles"] = double(frames.renderer().drawn_triangles(false));
  state.counters["drawn_per_frame"] = drawn / double(state.iterations());
  state.counters["mesh_bytes_per_frame"] =
      double(after.mesh_bytes - before.mesh_bytes) / double(state.iterations());
  state.counters["line_bytes_per_frame"] =
      double(after.line_bytes - before.line_bytes) / double(state.iterations());
  state.SetLabel(swbench::render_context()->description());
}

void BM_EncodePng(benchmark::State& state) {
  if (!have_context(state)) return;
  sw::app::Session s("torus:res=1000x500");
  sw::app::HeadlessFrames frames(s, 800, 600);
  const sw::render::Image img = frames.draw();
  const auto file = std::filesystem::temp_directory_path() / "bench_render_walk.png";
  for (auto _ : state) sw::render::write_png(file, img, true);
  std::filesystem::remove(file);
}

}  // namespace

// torus res=UxV gives 2·U·V triangles.
BENCHMARK_CAPTURE(BM_HeadlessWalkFrame, torus_100k, "torus:res=250x200")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_HeadlessWalkFrame, torus_1M, "torus:res=1000x500")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_HeadlessWalkFrame, torus_10M, "torus:res=3162x1581")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond)->UseRealTime();
