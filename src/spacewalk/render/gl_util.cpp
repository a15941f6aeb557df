// GL programs and data of the renderer (detail/gl_util.hpp).
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/detail/gl_util.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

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

// Texels per row of a data texture: the WebGL2 minimum of GL_MAX_TEXTURE_SIZE, so rows fit
// every context and only the height grows.
constexpr int kDataTextureWidth = 2048;

}  // namespace

glsl::Dialect current_dialect() {
#ifdef __EMSCRIPTEN__
  return glsl::Dialect::kEssl300;
#else
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return v && std::strncmp(v, "OpenGL ES", 9) == 0 ? glsl::Dialect::kEssl300
                                                   : glsl::Dialect::kGlsl330;
#endif
}

GLuint link_program(const glsl::ProgramSource& program) {
  const glsl::Dialect d = current_dialect();
  GLuint p = glCreateProgram();
  GLuint a = compile(GL_VERTEX_SHADER, glsl::stage_source(d, program.vertex), program.name);
  GLuint c = 0;
  try {
    c = compile(GL_FRAGMENT_SHADER, glsl::stage_source(d, program.fragment), program.name);
  } catch (...) {
    glDeleteShader(a);
    glDeleteProgram(p);
    throw;
  }
  glAttachShader(p, a);
  glAttachShader(p, c);
  glLinkProgram(p);
  glDeleteShader(a);
  glDeleteShader(c);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok)
    throw Error(
        fmt::format("GL program '{}' does not link: {}", program.name, failure_log(p, true)));
  return p;
}

void set_sampler(GLuint prog, const char* name, int unit) {
  glUseProgram(prog);
  glUniform1i(glGetUniformLocation(prog, name), unit);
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

DataTexture::~DataTexture() {
  if (tex_) glDeleteTextures(1, &tex_);
}

void DataTexture::upload(const void* data, size_t texels) {
  const bool integer = kind_ == Kind::kInt;
  const GLenum internal = integer ? GL_RGBA32I : GL_RGBA32F,
               format = integer ? GL_RGBA_INTEGER : GL_RGBA, type = integer ? GL_INT : GL_FLOAT;
  const size_t n = std::max<size_t>(texels, 1);
  const int w = int(std::min<size_t>(n, kDataTextureWidth));
  const size_t rows = (n + size_t(w) - 1) / size_t(w);
  if (!tex_) {
    glGenTextures(1, &tex_);
    glBindTexture(GL_TEXTURE_2D, tex_);
    // Data, not images: exact texels (integer and float textures filter nothing in WebGL2).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  glBindTexture(GL_TEXTURE_2D, tex_);
  if (w != w_ || rows > size_t(h_)) {
    GLint max_side = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_side);
    if (rows > size_t(max_side))
      throw Error(
          fmt::format("{} texels of mesh data exceed the largest texture of this GL ({} x {})",
                      texels, w, max_side));
    w_ = w, h_ = int(rows);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), w_, h_, 0, format, type, nullptr);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const std::int32_t one[4] = {1, 1, 1, 1};
  const float onef[4] = {1, 1, 1, 1};
  const char* bytes = static_cast<const char*>(data);
  if (texels == 0)
    bytes = integer ? reinterpret_cast<const char*>(one) : reinterpret_cast<const char*>(onef);
  const size_t full = n / size_t(w), rest = n % size_t(w);
  if (full) glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, GLsizei(full), format, type, bytes);
  if (rest)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, GLint(full), GLsizei(rest), 1, format, type,
                    bytes + full * size_t(w) * 16);
  glBindTexture(GL_TEXTURE_2D, 0);
  texels_ = texels;
}

void DataTexture::bind(int unit) {
  if (!tex_) upload(nullptr, 0);
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, tex_);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace sw::render::detail
