#pragma once
/// \file context.hpp
/// An OpenGL 3.3 core context the renderer draws with. Two implementations: EglContext
/// (headless, this module) and the GLFW window of the viewer (app/detail/window.hpp). libepoxy
/// resolves GL entry points for both, so the same Renderer runs in either.
#include <memory>
#include <string>

namespace sw::render {

class Context {
 public:
  virtual ~Context() = default;
  /// Make this context current on the calling thread.
  virtual void make_current() = 0;
  /// Human-readable GL_RENDERER / GL_VERSION of the context.
  virtual std::string description() const = 0;
};

/// Headless context through EGL: the surfaceless Mesa platform chosen explicitly
/// (EGL_PLATFORM_SURFACELESS_MESA; the default EGL display fails without X), then the
/// EGL device platform (NVIDIA and other vendor drivers), then the default display. Draws
/// go to framebuffer objects (render/framebuffer.hpp); no window system is touched.
class EglContext : public Context {
 public:
  /// \throw sw::Error with the EGL error when no platform gives a GL 3.3 core context
  EglContext();
  ~EglContext() override;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  void make_current() override;
  std::string description() const override;
  /// Which platform worked: "surfaceless", "device" or "default".
  const std::string& platform() const { return platform_; }

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_;
};

/// Create the headless context, or throw with a message that says why.
std::unique_ptr<Context> make_headless_context();

/// Human-readable "GL_RENDERER, GL_VERSION" of the current context.
std::string gl_description();

}  // namespace sw::render
