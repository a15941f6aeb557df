// png_framed IMAGE.png...: checks that pictures are framed, nothing drawn in a border
// kMargin pixels wide (the colour of the top-left pixel is the background): an object the
// edge of the picture cuts off shows in that border. One line per picture; exit 1 when one
// is not framed or cannot be read. Used by the examples' tests (examples/run_pair.cmake).
#include <spacewalk/render/image.hpp>

#include <cstdio>
#include <cstring>
#include <exception>

namespace {
constexpr int kMargin = 2;  // pixels
}

int main(int argc, char** argv) {
  int failed = argc < 2 ? 1 : 0;
  for (int i = 1; i < argc; ++i) {
    try {
      const sw::render::Image img = sw::render::read_png(argv[i]);
      const std::uint8_t* bg = img.pixel(0, 0);
      long drawn = 0;
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
          const bool border =
              x < kMargin || y < kMargin || x >= img.width - kMargin || y >= img.height - kMargin;
          if (border && std::memcmp(img.pixel(x, y), bg, 4) != 0) ++drawn;
        }
      if (drawn > 0) {
        std::printf("%s: %dx%d, %ld pixels of its %d-pixel border are drawn on (cut off)\n",
                    argv[i], img.width, img.height, drawn, kMargin);
        failed = 1;
      } else {
        std::printf("%s: %dx%d, framed\n", argv[i], img.width, img.height);
      }
    } catch (const std::exception& e) {
      std::printf("%s: %s\n", argv[i], e.what());
      failed = 1;
    }
  }
  return failed;
}
