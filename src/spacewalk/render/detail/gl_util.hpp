#pragma once
/// \file gl_util.hpp
/// GL programs and buffers of the renderer: compiling and linking the shaders, packing R^N
/// points into vec4 attribute blocks, binding those blocks, index buffers.
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/render/detail/gl.hpp>

#include <string>
#include <vector>

namespace sw::render::detail {

/// Primitive-restart index that separates the polylines of one line strip buffer.
inline constexpr GLuint kRestart = 0xFFFFFFFFu;
/// Attribute blocks of four coordinates the vertex shader reads: N <= 16 is transformed on the
/// GPU, larger N through the CPU fallback (cpu_view4).
inline constexpr int kMaxGpuBlocks = 4;

/// Compile and link a program from vertex, optional geometry (empty = none) and fragment
/// sources. \throw sw::Error with the GL log naming `what`
GLuint link_program(const std::string& vs, const std::string& gs, const std::string& fs,
                    const char* what);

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

/// Point the vec4 attributes first_loc .. first_loc + 3 of the bound VAO at `vbo`: `blocks` of
/// them enabled (from `offset_floats`, `stride_blocks` vec4s per vertex, 0 = blocks), the rest
/// disabled and zero.
void bind_blocks(GLuint vbo, int first_loc, int blocks, size_t offset_floats = 0,
                 int stride_blocks = 0);

/// (Re)fill an index buffer, creating it on first use; returns the index count. Bound through
/// GL_COPY_WRITE_BUFFER so the bound VAO's element binding is left alone.
GLsizei upload_indices(GLuint& ebo, const std::vector<GLuint>& idx, GLenum usage);

}  // namespace sw::render::detail
