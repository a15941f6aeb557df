#pragma once
/// \file image.hpp
/// RGBA8 images read back from the renderer, and safe PNG / JPEG output (stb_image_write):
/// never overwrite an existing file unless asked, always write to a temporary file in the
/// same folder and rename it into place so an interrupted run leaves no half file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sw::render {

/// Row-major RGBA8 image, row 0 at the TOP (as PNG stores it).
struct Image {
  int width = 0;                   ///< pixels per row
  int height = 0;                  ///< rows
  std::vector<std::uint8_t> rgba;  ///< 4 bytes per pixel

  /// An empty image (0×0).
  Image() = default;
  /// A w×h image, every pixel transparent black.
  /// \param w  width in pixels
  /// \param h  height in pixels
  Image(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0) {}
  /// \param x  column, 0 at the left
  /// \param y  row, 0 at the top
  /// \return its 4 bytes R, G, B, A
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
  /// \param x  column, 0 at the left
  /// \param y  row, 0 at the top
  /// \return its 4 bytes R, G, B, A, writable
  std::uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * width + x) * 4]; }
};

/// Image file formats the writers know, chosen by the file name's extension.
enum class ImageFormat { kPng, kJpeg };

/// Largest image side the renderer accepts (8k); beyond it llvmpipe needs gigabytes.
inline constexpr int kMaxImageSide = 8192;

/// JPEG quality of write_image (stb_image_write scale 1..100).
inline constexpr int kJpegQuality = 92;

/// The format named by `path`'s extension (.png, .jpg, .jpeg; case-insensitive).
/// \throw ArgumentError naming the file and extension when it is neither
/// \param path  an image file name
/// \return PNG or JPEG
ImageFormat image_format(const std::filesystem::path& path);

/// Write `img` as PNG.
/// \param path   destination
/// \param force  replace an existing file
/// \throw IoError when the file exists and !force, is a folder, or writing/renaming fails
/// \param img    the image
void write_png(const std::filesystem::path& path, const Image& img, bool force);

/// Write `img` in the format its extension names (image_format()); JPEG drops the alpha
/// channel, so an image with any alpha below 255 is refused as JPEG.
/// \throw ArgumentError for an unknown extension or translucent JPEG
/// \throw IoError as write_png
/// \param path   destination (.png, .jpg or .jpeg)
/// \param img    the image
/// \param force  replace an existing file
void write_image(const std::filesystem::path& path, const Image& img, bool force);

/// Check, before any work is spent, that `path` can take an image: extension known, not an
/// existing file (unless `force`), not a folder, its folder exists.
/// \throw ArgumentError, IoError with one line naming the file and the problem
/// \param path   the image file to be written
/// \param force  an existing file may be replaced
void check_image_path(const std::filesystem::path& path, bool force);

/// Write `text` (an SVG) to `path` through a temporary sibling file and a rename, as the
/// images are. \throw ArgumentError unless the extension is .svg \throw IoError as write_png
/// \param path   destination (.svg)
/// \param text   the SVG document
/// \param force  replace an existing file
void write_svg(const std::filesystem::path& path, const std::string& text, bool force);

/// check_image_path for an SVG: extension .svg, not a folder, no existing file unless
/// `force`, its folder exists. \throw ArgumentError, IoError
/// \param path   the SVG file to be written
/// \param force  an existing file may be replaced
void check_svg_path(const std::filesystem::path& path, bool force);

/// Read a PNG (or any stb_image format) as RGBA8.
/// \throw IoError when it cannot be read
/// \param path  the image file
/// \return its pixels, 4 channels
Image read_png(const std::filesystem::path& path);

/// First `dir/prefix-NNNN.png` (NNNN from `start`, 4+ digits) that does not exist yet:
/// auto-numbered screenshots that never overwrite.
/// \param dir     the folder
/// \param prefix  the name before the number
/// \param start   the first number tried
/// \param ext     the extension, with its dot
/// \return the path
/// \throw IoError when every number up to 10^8 is taken
std::filesystem::path next_numbered_path(const std::filesystem::path& dir,
                                         const std::string& prefix, int start = 1,
                                         const std::string& ext = ".png");

/// Parse "WxH" (e.g. "1280x800").
/// \throw ArgumentError when malformed or a side outside 1..kMaxImageSide
/// \param s  the text ('x' or 'X' between the sides)
/// \param w  set to the width
/// \param h  set to the height
void parse_size(const std::string& s, int& w, int& h);

}  // namespace sw::render
