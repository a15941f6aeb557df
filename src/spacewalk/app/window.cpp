#include <spacewalk/app/detail/window.hpp>
#include <spacewalk/core/error.hpp>

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <fmt/format.h>

namespace sw::app {
namespace {

std::string g_last_error;
void on_error(int code, const char* msg) {
  g_last_error = fmt::format("GLFW error 0x{:x}: {}", code, msg);
}

// GLFW is initialised once per process and terminated at exit.
bool init_glfw(std::string& why) {
  static int state = 0;  // 0 untried, 1 ok, -1 failed
  if (state == 0) {
    glfwSetErrorCallback(on_error);
    state = glfwInit() ? 1 : -1;
    if (state == 1) std::atexit(glfwTerminate);
  }
  if (state < 0) why = g_last_error.empty() ? "glfwInit failed" : g_last_error;
  return state > 0;
}

}  // namespace

bool display_available(std::string& why) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    why = "no display (DISPLAY is not set)";
    return false;
  }
  return init_glfw(why);
}

Window::Window(int width, int height, const std::string& title, bool visible, int samples) {
  std::string why;
  if (!init_glfw(why)) throw Error("cannot open a window: " + why);
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, samples);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  win_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!win_) throw Error("cannot open a GL 3.3 core window: " + g_last_error);
  glfwMakeContextCurrent(win_);
  glfwSwapInterval(1);
}

Window::~Window() {
  if (win_) glfwDestroyWindow(win_);
}

void Window::make_current() {
  glfwMakeContextCurrent(win_);
}
std::string Window::description() const {
  return render::gl_description() + " via GLFW";
}
bool Window::should_close() const {
  return glfwWindowShouldClose(win_);
}
void Window::swap() {
  glfwSwapBuffers(win_);
}
void Window::framebuffer_size(int& w, int& h) const {
  glfwGetFramebufferSize(win_, &w, &h);
}

}  // namespace sw::app
