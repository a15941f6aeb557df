// The font file of every label spacewalk draws (font_file.hpp).
#include <spacewalk/render/font_file.hpp>

#include <cstdlib>

namespace sw::render {

std::string font_file() {
  const char* env = std::getenv("SPACEWALK_FONT");
  return env && *env ? env : kDejaVuSansPath;
}

}  // namespace sw::render
