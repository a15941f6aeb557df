#pragma once
// Shared by the headless rendering tests: one EGL context per test process, and a skip (with
// the reason) where this machine has no headless OpenGL.
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>

namespace rendertest {

inline std::string& context_error() {
  static std::string why;
  return why;
}

/// The process's headless context, created on first use; nullptr (see context_error()) where
/// EGL cannot give one.
inline sw::render::Context* context() {
  static std::unique_ptr<sw::render::Context> ctx;
  if (!ctx && context_error().empty()) {
    try {
      ctx = sw::render::make_headless_context();
    } catch (const sw::Error& e) {
      context_error() = e.what();
    }
  }
  return ctx.get();
}

/// A pixel of the default white background (every channel above 250).
inline bool is_background(const std::uint8_t* p) {
  return p[0] > 250 && p[1] > 250 && p[2] > 250;
}

/// Pixels of `img` that are not background.
inline size_t count_object(const sw::render::Image& img) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += !is_background(img.pixel(x, y));
  return n;
}

}  // namespace rendertest

#define NEED_GL()                                                                            \
  do {                                                                                       \
    if (!rendertest::context())                                                              \
      GTEST_SKIP() << "no headless OpenGL on this machine: " << rendertest::context_error(); \
  } while (0)
