#pragma once
/// \file window.hpp
/// The viewer's GLFW window: an OpenGL 3.3 core context (libepoxy resolves GL, as for the
/// headless EGL context) implementing render::Context.
#include <spacewalk/render/context.hpp>

#include <string>

struct GLFWwindow;

namespace sw::app {

/// True when GLFW can open a window here (an X display is reachable).
/// \param why  filled with the reason when false
bool display_available(std::string& why);

class Window : public render::Context {
 public:
  /// \param samples MSAA samples of the window's framebuffer (0 = none)
  /// \throw sw::Error when there is no display or no GL 3.3 core context
  Window(int width, int height, const std::string& title, bool visible = true, int samples = 4);
  ~Window() override;
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  void make_current() override;
  std::string description() const override;
  GLFWwindow* handle() const { return win_; }
  bool should_close() const;
  void swap();
  /// Framebuffer size in pixels (may differ from the window size on HiDPI).
  void framebuffer_size(int& w, int& h) const;

 private:
  GLFWwindow* win_ = nullptr;
};

}  // namespace sw::app
