#pragma once
// The headless GL context of a rendering benchmark: made on first use, once per process; a
// benchmark without one is skipped with the reason.
#include <spacewalk/render/context.hpp>

#include <benchmark/benchmark.h>

#include <exception>
#include <memory>

namespace swbench {

/// The process's context (null until have_context() succeeds).
inline std::unique_ptr<sw::render::Context>& render_context() {
  static std::unique_ptr<sw::render::Context> ctx;
  return ctx;
}

/// Make the context on first use. \return false (the benchmark skipped) where EGL gives none
inline bool have_context(benchmark::State& state) {
  if (render_context()) return true;
  try {
    render_context() = sw::render::make_headless_context();
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
}

}  // namespace swbench
