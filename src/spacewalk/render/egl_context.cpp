// Headless OpenGL through EGL (no X). See context.hpp for the platform order.
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/context.hpp>

#include <epoxy/egl.h>
#include <fmt/format.h>

#include <vector>

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

namespace sw::render {
namespace {

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  std::string s = std::string(" ") + list + " ";
  return s.find(std::string(" ") + name + " ") != std::string::npos;
}

// Try to initialise `dpy` and create a GL 3.3 core (or OpenGL ES 3.0) context on it; false (dpy
// terminated) if not.
bool try_display(EGLDisplay dpy, GlApi api, EGLDisplay& out_dpy, EGLContext& out_ctx,
                 std::string& why) {
  const bool es = api == GlApi::kGles3;
  if (dpy == EGL_NO_DISPLAY) {
    why += "no display; ";
    return false;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) {
    why += fmt::format("eglInitialize failed (0x{:x}); ", eglGetError());
    return false;
  }
  if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) {
    why += es ? "no OpenGL ES API; " : "no desktop OpenGL API; ";
    eglTerminate(dpy);
    return false;
  }
  const EGLint cfg_attr[] = {EGL_RENDERABLE_TYPE,
                             es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT,
                             EGL_RED_SIZE,
                             8,
                             EGL_GREEN_SIZE,
                             8,
                             EGL_BLUE_SIZE,
                             8,
                             EGL_SURFACE_TYPE,
                             0,
                             EGL_NONE};
  EGLConfig cfg = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, cfg_attr, &cfg, 1, &n) || n < 1) cfg = nullptr;  // no-config context
  const EGLint gl_attr[] = {EGL_CONTEXT_MAJOR_VERSION,
                            3,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  const EGLint es_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, es ? es_attr : gl_attr);
  if (ctx == EGL_NO_CONTEXT) {
    why += fmt::format("no {} context (0x{:x}); ", es ? "OpenGL ES 3.0" : "GL 3.3 core",
                       eglGetError());
    eglTerminate(dpy);
    return false;
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    why += fmt::format("surfaceless eglMakeCurrent failed (0x{:x}); ", eglGetError());
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return false;
  }
  out_dpy = dpy;
  out_ctx = ctx;
  return true;
}

}  // namespace

EglContext::EglContext(GlApi api) {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  EGLDisplay dpy = EGL_NO_DISPLAY;
  EGLContext ctx = EGL_NO_CONTEXT;
  std::string why;
  bool ok = false;
  if (has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    why += "surfaceless: ";
    ok = try_display(
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), api,
        dpy, ctx, why);
    if (ok) platform_ = "surfaceless";
  }
  if (!ok && has_extension(client_ext, "EGL_EXT_platform_device")) {
    why += "device: ";
    EGLDeviceEXT devs[16];
    EGLint nd = 0;
    if (eglQueryDevicesEXT(16, devs, &nd))
      for (EGLint i = 0; i < nd && !ok; ++i) {
        ok = try_display(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devs[i], nullptr), api,
                         dpy, ctx, why);
        if (ok) platform_ = "device";
      }
  }
  if (!ok) {
    why += "default: ";
    ok = try_display(eglGetDisplay(EGL_DEFAULT_DISPLAY), api, dpy, ctx, why);
    if (ok) platform_ = "default";
  }
  if (!ok)
    throw Error("headless OpenGL unavailable (EGL): " + why +
                "install Mesa's EGL (scripts/install-deps.sh: libegl-mesa0 libgl1-mesa-dri)");
  display_ = dpy;
  context_ = ctx;
}

EglContext::~EglContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
}

void EglContext::make_current() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw Error(fmt::format("eglMakeCurrent failed (0x{:x})", eglGetError()));
}

std::string EglContext::description() const {
  return gl_description() + " via EGL " + platform_;
}

std::unique_ptr<Context> make_headless_context(GlApi api) {
  return std::make_unique<EglContext>(api);
}

}  // namespace sw::render
