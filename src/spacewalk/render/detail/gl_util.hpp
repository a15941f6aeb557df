#pragma once
/// \file gl_util.hpp
/// GL programs and data of the renderer: compiling and linking the shaders for the context's
/// dialect, packing R^N points into vec4 blocks, and the 2D data textures the shaders read
/// points, tangent planes, colours and triangle and segment records from.
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/render/detail/gl.hpp>
#include <spacewalk/render/detail/shaders.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sw::render::detail {

/// vec4 blocks of coordinates the vertex shader reads per point: N <= 16 is transformed on
/// the GPU, larger N through the CPU fallback (cpu_view4).
inline constexpr int kMaxGpuBlocks = 4;

/// The dialect of the current context: GLSL ES 3.00 for an OpenGL ES context (and WebGL2),
/// else GLSL 3.30 core. \pre a current GL context
glsl::Dialect current_dialect();

/// Compile and link `program` for the current context's dialect.
/// \throw sw::Error with the GL log naming the program
GLuint link_program(const glsl::ProgramSource& program);

/// Make `prog` current and point its sampler uniform `name` at texture unit `unit`.
void set_sampler(GLuint prog, const char* name, int unit);

/// vec4 blocks needed for N coordinates (at least one).
inline int blocks_for(int n) {
  return n > 0 ? (n + 3) / 4 : 1;
}

/// `count` points of N doubles minus `center` as floats, padded into `blocks` vec4s per point.
std::vector<float> pack_blocks(const double* pts, size_t count, int N, int blocks,
                               const Vec& center);

/// The CPU fallback for N > 16: the first four rows of R applied to (p − shift), one vec4 per
/// point.
std::vector<float> cpu_view4(const double* pts, size_t count, int N, const Mat& R,
                             const Vec& shift);

/// A 2D RGBA32F or RGBA32I texture used as an array of texels, filled row by row (the
/// shaders' texel() / itexel() read texel i at (i mod width, i div width)): the WebGL2 form of
/// a buffer texture.
class DataTexture {
 public:
  enum class Kind { kFloat, kInt };
  explicit DataTexture(Kind kind = Kind::kFloat) : kind_(kind) {}
  ~DataTexture();
  DataTexture(const DataTexture&) = delete;
  DataTexture& operator=(const DataTexture&) = delete;

  /// Store `texels` texels (4 values each) from `data`, growing the texture when needed.
  /// \throw sw::Error when they exceed the largest texture the context offers
  void upload(const void* data, size_t texels);
  void upload(const std::vector<float>& v) { upload(v.data(), v.size() / 4); }
  void upload(const std::vector<std::int32_t>& v) { upload(v.data(), v.size() / 4); }
  /// Bind to texture unit `unit` (a 1×1 texel of ones when nothing was uploaded).
  void bind(int unit);
  size_t texels() const { return texels_; }

 private:
  Kind kind_;
  GLuint tex_ = 0;
  int w_ = 0, h_ = 0;
  size_t texels_ = 0;
};

}  // namespace sw::render::detail
