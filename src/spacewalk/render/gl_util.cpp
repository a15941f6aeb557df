// GL programs and buffers of the renderer (detail/gl_util.hpp).
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/detail/gl_util.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace sw::render::detail {
namespace {

// The GL info log of a shader or a program that failed, after deleting the object.
std::string failure_log(GLuint obj, bool program) {
  char log[4096] = {};
  if (program) {
    glGetProgramInfoLog(obj, sizeof log, nullptr, log);
    glDeleteProgram(obj);
  } else {
    glGetShaderInfoLog(obj, sizeof log, nullptr, log);
    glDeleteShader(obj);
  }
  return log;
}

GLuint compile(GLenum type, const std::string& src, const char* what) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok)
    throw Error(fmt::format("GL shader '{}' does not compile: {}", what, failure_log(s, false)));
  return s;
}

}  // namespace

GLuint link_program(const std::string& vs, const std::string& gs, const std::string& fs,
                    const char* what) {
  GLuint p = glCreateProgram();
  GLuint a = compile(GL_VERTEX_SHADER, vs, what), c = compile(GL_FRAGMENT_SHADER, fs, what), b = 0;
  glAttachShader(p, a);
  glAttachShader(p, c);
  if (!gs.empty()) {
    b = compile(GL_GEOMETRY_SHADER, gs, what);
    glAttachShader(p, b);
  }
  glLinkProgram(p);
  glDeleteShader(a);
  glDeleteShader(c);
  if (b) glDeleteShader(b);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok)
    throw Error(fmt::format("GL program '{}' does not link: {}", what, failure_log(p, true)));
  return p;
}

std::vector<float> pack_blocks(const double* pts, size_t count, int N, int blocks,
                               const Vec& center) {
  std::vector<float> out(count * blocks * 4, 0.0f);
  for (size_t i = 0; i < count; ++i)
    for (int k = 0; k < N; ++k) out[i * blocks * 4 + k] = float(pts[i * N + k] - center[k]);
  return out;
}

std::vector<float> cpu_view4(const double* pts, size_t count, int N, const Mat& R,
                             const Vec& shift) {
  std::vector<float> out(count * 4, 0.0f);
  const int rows = std::min<int>(4, R.rows());
  for (size_t i = 0; i < count; ++i) {
    Eigen::Map<const Vec> p(pts + i * N, N);
    for (int r = 0; r < rows; ++r) out[i * 4 + r] = float(R.row(r).dot(p - shift));
  }
  return out;
}

void bind_blocks(GLuint vbo, int first_loc, int blocks, size_t offset_floats, int stride_blocks) {
  if (!stride_blocks) stride_blocks = blocks;
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  for (int j = 0; j < kMaxGpuBlocks; ++j) {
    if (j < blocks) {
      glEnableVertexAttribArray(first_loc + j);
      glVertexAttribPointer(
          first_loc + j, 4, GL_FLOAT, GL_FALSE, stride_blocks * 16,
          reinterpret_cast<void*>((offset_floats + size_t(j) * 4) * sizeof(float)));
    } else {
      glDisableVertexAttribArray(first_loc + j);
      glVertexAttrib4f(first_loc + j, 0, 0, 0, 0);
    }
  }
}

GLsizei upload_indices(GLuint& ebo, const std::vector<GLuint>& idx, GLenum usage) {
  if (!ebo) glGenBuffers(1, &ebo);
  glBindBuffer(GL_COPY_WRITE_BUFFER, ebo);
  glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(idx.size() * sizeof(GLuint)), idx.data(), usage);
  glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
  return GLsizei(idx.size());
}

}  // namespace sw::render::detail
