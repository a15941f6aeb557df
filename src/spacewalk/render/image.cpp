// PNG and JPEG output through stb_image_write (libstb from Debian provides the implementation),
// written through the atomic file writer so no half-written image is ever visible.
#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/image.hpp>

#include <stb_image.h>
#include <stb_image_write.h>

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <string>
#include <system_error>

namespace sw::render {

namespace fs = std::filesystem;

ImageFormat image_format(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return ImageFormat::kPng;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::kJpeg;
  throw ArgumentError(fmt::format(
      "{}: unknown image extension '{}' (the format follows the extension: .png, .jpg, .jpeg)",
      path.string(), ext));
}

void check_image_path(const fs::path& path, bool force) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw IoError(fmt::format("{}: is a folder, expected an image file name", path.string()));
  image_format(path);
  if (!force && fs::exists(path, ec)) throw FileExistsError(path.string());
  const fs::path dir = path.parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw IoError(fmt::format("{}: folder {} does not exist", path.string(), dir.string()));
}

namespace {

void write_encoded(const fs::path& path, const Image& img, bool force, ImageFormat format) {
  if (img.width <= 0 || img.height <= 0 || img.rgba.size() != size_t(img.width) * img.height * 4)
    throw IoError(
        fmt::format("{}: refusing to write an empty or inconsistent image", path.string()));
  check_image_path(path, force);
  // stb encodes into memory (its C callback must not throw); the one atomic writer puts the
  // bytes on disk.
  std::string bytes;
  auto append = [](void* out, void* data, int size) {
    static_cast<std::string*>(out)->append(static_cast<const char*>(data), size_t(size));
  };
  const bool ok = format == ImageFormat::kPng
                      ? stbi_write_png_to_func(append, &bytes, img.width, img.height, 4,
                                               img.rgba.data(), img.width * 4)
                      : stbi_write_jpg_to_func(append, &bytes, img.width, img.height, 4,
                                               img.rgba.data(), kJpegQuality);
  if (!ok)
    throw IoError(fmt::format("{}: cannot encode {}", path.string(),
                              format == ImageFormat::kPng ? "PNG" : "JPEG"));
  write_file_atomic(path, force, bytes);
}

}  // namespace

void write_png(const fs::path& path, const Image& img, bool force) {
  write_encoded(path, img, force, ImageFormat::kPng);
}

void write_image(const fs::path& path, const Image& img, bool force) {
  check_image_path(path, force);
  const ImageFormat format = image_format(path);
  if (format == ImageFormat::kJpeg)
    for (size_t i = 3; i < img.rgba.size(); i += 4)
      if (img.rgba[i] != 255)
        throw ArgumentError(fmt::format(
            "{}: JPEG has no alpha channel; write a .png for a transparent image", path.string()));
  write_encoded(path, img, force, format);
}

void check_svg_path(const fs::path& path, bool force) {
  std::error_code ec;
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".svg")
    throw ArgumentError(fmt::format("{}: expected a .svg file name for the paths", path.string()));
  if (fs::is_directory(path, ec))
    throw IoError(fmt::format("{}: is a folder, expected an SVG file name", path.string()));
  if (!force && fs::exists(path, ec)) throw FileExistsError(path.string());
  const fs::path dir = path.parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw IoError(fmt::format("{}: folder {} does not exist", path.string(), dir.string()));
}

void write_svg(const fs::path& path, const std::string& text, bool force) {
  check_svg_path(path, force);
  write_file_atomic(path, force, text);
}

Image read_png(const fs::path& path) {
  int w = 0, h = 0, c = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &c, 4);
  if (!data)
    throw IoError(fmt::format("{}: cannot read image: {}", path.string(), stbi_failure_reason()));
  Image img(w, h);
  std::copy(data, data + size_t(w) * h * 4, img.rgba.begin());
  stbi_image_free(data);
  return img;
}

fs::path next_numbered_path(const fs::path& dir, const std::string& prefix, int start,
                            const std::string& ext) {
  std::error_code ec;
  for (int i = std::max(start, 0); i < 100000000; ++i) {
    fs::path p = dir / fmt::format("{}-{:04d}{}", prefix, i, ext);
    if (!fs::exists(p, ec)) return p;
  }
  throw IoError(fmt::format("{}: no free file name for {}-NNNN{}", dir.string(), prefix, ext));
}

void parse_size(const std::string& s, int& w, int& h) {
  auto x = s.find_first_of("xX");
  auto bad = [&] {
    return ArgumentError(
        fmt::format("size '{}': expected WxH with sides 1..{}, e.g. 1024x768", s, kMaxImageSide));
  };
  if (x == std::string::npos) throw bad();
  auto parse = [&](const char* b, const char* e, int& v) {
    auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e || v < 1 || v > kMaxImageSide) throw bad();
  };
  parse(s.data(), s.data() + x, w);
  parse(s.data() + x + 1, s.data() + s.size(), h);
}

}  // namespace sw::render
