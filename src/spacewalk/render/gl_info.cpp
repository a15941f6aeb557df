// What the current GL context is (context.hpp): its description, and whether it rasterizes
// in software.
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/detail/gl.hpp>

#include <fmt/format.h>

namespace sw::render {

std::string gl_description() {
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return fmt::format("{}, GL {}", r ? r : "?", v ? v : "?");
}

bool software_gl() {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!r) return false;
  const std::string s(r);
  return s.find("llvmpipe") != std::string::npos || s.find("softpipe") != std::string::npos ||
         s.find("swrast") != std::string::npos;
}

}  // namespace sw::render
