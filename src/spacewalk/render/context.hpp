#pragma once
/// \file context.hpp
/// An OpenGL context the renderer draws with (GL 3.3 core, or OpenGL ES 3.0). Two
/// implementations on the desktop: EglContext (headless, egl_context.cpp, the one file of
/// render/ that needs EGL) and the GLFW window of the viewer (app/detail/window.hpp). libepoxy
/// resolves GL entry points for both, so the same Renderer runs in either.
#include <memory>
#include <string>

namespace sw::render {

/// The API of a headless context: desktop OpenGL 3.3 core (what the viewer and the commands
/// use), or OpenGL ES 3.0, the API WebGL2 exposes, to run the renderer's ES path natively.
enum class GlApi { kDesktop, kGles3 };

/// An OpenGL context the renderer can make current (see the file comment).
class Context {
 public:
  /// Destroys the context.
  virtual ~Context() = default;
  /// Make this context current on the calling thread.
  virtual void make_current() = 0;
  /// Human-readable GL_RENDERER / GL_VERSION of the context.
  /// \return "GL_RENDERER, GL_VERSION"
  virtual std::string description() const = 0;
};

/// Headless context through EGL: the surfaceless Mesa platform chosen explicitly
/// (EGL_PLATFORM_SURFACELESS_MESA; the default EGL display fails without X), then the
/// EGL device platform (NVIDIA and other vendor drivers), then the default display. Draws
/// go to framebuffer objects (render/framebuffer.hpp); no window system is touched.
class EglContext : public Context {
 public:
  /// \throw sw::Error with the EGL error when no platform gives a context of `api`
  /// \param api  desktop OpenGL 3.3 core or OpenGL ES 3.0
  explicit EglContext(GlApi api = GlApi::kDesktop);
  /// Releases and destroys the EGL context.
  ~EglContext() override;
  /// Not copyable: it owns the EGL context.
  EglContext(const EglContext&) = delete;
  /// Not assignable, as it is not copyable.
  EglContext& operator=(const EglContext&) = delete;
  void make_current() override;
  std::string description() const override;
  /// Which platform worked: "surfaceless", "device" or "default".
  /// \return the platform's word
  const std::string& platform() const { return platform_; }

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_;
};

/// Create the headless context, or throw with a message that says why.
/// \param api  desktop OpenGL 3.3 core or OpenGL ES 3.0
/// \return the context
/// \throw sw::Error with the reason (as EglContext)
std::unique_ptr<Context> make_headless_context(GlApi api = GlApi::kDesktop);

/// Human-readable "GL_RENDERER, GL_VERSION" of the current context.
/// \return the description
/// \pre a current GL context
std::string gl_description();

/// True when the current GL context is a software rasterizer (Mesa llvmpipe / softpipe /
/// swrast), where the viewer turns MSAA off and relies on the level of detail.
/// \pre a current GL context
/// \return whether it is a software rasterizer
bool software_gl();

}  // namespace sw::render
