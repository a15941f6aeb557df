// One shader source for desktop GL 3.3 core and for GLSL ES 3.00 (WebGL2): the sources follow
// WebGL2's rules, compile in both dialects (glslangValidator, glslang-tools), and the renderer
// draws the same pictures on an OpenGL ES 3.0 context as on desktop GL.
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/detail/shaders.hpp>
#include <spacewalk/render/picture.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sw;
using namespace sw::render;

namespace {

std::string all_pieces(const glsl::ProgramSource& p) {
  std::string s;
  for (const auto* stage : {&p.vertex, &p.fragment})
    for (const char* piece : *stage)
      if (piece) s += piece;
  return s;
}

}  // namespace

TEST(Shaders, SourcesFollowTheWebGL2Rules) {
  for (const glsl::ProgramSource* p : glsl::kPrograms) {
    const std::string s = all_pieces(*p);
    // The prelude gives the version; the sources work without geometry shaders and buffer
    // textures, which WebGL2 lacks.
    for (const char* banned : {"#version", "gl_PrimitiveID", "samplerBuffer", "EmitVertex",
                               "EndPrimitive", "gl_in", "double", "dvec", "gl_PointSize"})
      EXPECT_EQ(s.find(banned), std::string::npos) << p->name << " uses " << banned;
  }
  for (glsl::Dialect d : {glsl::Dialect::kGlsl330, glsl::Dialect::kEssl300}) {
    const std::string v = glsl::stage_source(d, glsl::kMeshProgram.vertex);
    EXPECT_EQ(
        v.rfind(d == glsl::Dialect::kEssl300 ? "#version 300 es\n" : "#version 330 core\n", 0), 0u);
    EXPECT_EQ(v.find("#version", 1), std::string::npos) << "one #version line";
  }
}

TEST(Shaders, EverySourceCompilesAsGlsl330AndAsGlslEs300) {
  if (std::system("command -v glslangValidator >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "glslangValidator is not installed (Debian glslang-tools; "
                    "scripts/install-deps.sh installs it)";
  const fs::path dir = fs::temp_directory_path() / fmt::format("sw_shaders_{}", ::getpid());
  fs::create_directories(dir);
  int checked = 0;
  for (const glsl::ProgramSource* p : glsl::kPrograms)
    for (glsl::Dialect d : {glsl::Dialect::kGlsl330, glsl::Dialect::kEssl300})
      for (bool fragment : {false, true}) {
        const std::string name =
            fmt::format("{}-{}.{}", checked, d == glsl::Dialect::kEssl300 ? "es" : "gl",
                        fragment ? "frag" : "vert");
        const fs::path file = dir / name, log = dir / (name + ".log");
        std::ofstream(file) << glsl::stage_source(d, fragment ? p->fragment : p->vertex);
        const int rc = std::system(
            fmt::format("glslangValidator '{}' > '{}' 2>&1", file.string(), log.string()).c_str());
        std::ifstream in(log);
        const std::string out((std::istreambuf_iterator<char>(in)), {});
        EXPECT_EQ(rc, 0) << p->name << (fragment ? " fragment" : " vertex") << " stage as "
                         << (d == glsl::Dialect::kEssl300 ? "GLSL ES 3.00" : "GLSL 3.30") << ":\n"
                         << out;
        ++checked;
      }
  EXPECT_EQ(checked, int(glsl::kPrograms.size()) * 4);
  fs::remove_all(dir);
}

TEST(Shaders, AnOpenGlEs3ContextDrawsTheDesktopPictures) {
  struct Case {
    const char* spec;
    PictureOptions o;
  };
  std::vector<Case> cases;
  auto add = [&](const char* spec, auto&& tweak) {
    Case c{spec, {}};
    c.o.width = 240, c.o.height = 180;
    tweak(c.o);
    cases.push_back(c);
  };
  add("torus", [](PictureOptions&) {});
  add("torus", [](PictureOptions& o) { o.smooth = true, o.wireframe = true, o.opacity = 0.6; });
  add("klein-bottle", [](PictureOptions& o) { o.smooth = true; });  // depth colour in R^4
  add("spun-trefoil", [](PictureOptions&) {});
  add("s3", [](PictureOptions&) {});
  add("torus-knot", [](PictureOptions&) {});
  std::vector<std::vector<Image>> images(2);  // [es][case]
  for (int es : {1, 0}) {
    std::unique_ptr<Context> ctx;
    try {
      ctx = make_headless_context(es ? GlApi::kGles3 : GlApi::kDesktop);
    } catch (const Error& e) {
      GTEST_SKIP() << "no headless " << (es ? "OpenGL ES 3.0" : "GL 3.3") << " here: " << e.what();
    }
    if (es) {
      const std::string what = ctx->description();
      EXPECT_NE(what.find("OpenGL ES"), std::string::npos) << what;
    }
    for (const Case& c : cases) {
      const SimplicialComplex mesh = SimplicialComplex::build(shapes::make_shape(c.spec));
      images[es].push_back(render_picture(mesh, c.spec, c.o).image);
    }
  }
  for (size_t i = 0; i < cases.size(); ++i) {
    const Image &a = images[0][i], &b = images[1][i];
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    size_t differ = 0, drawn = 0;
    for (size_t k = 0; k < a.rgba.size(); k += 4) {
      int m = 0;
      for (int j = 0; j < 3; ++j)
        m = std::max(m, std::abs(int(a.rgba[k + j]) - int(b.rgba[k + j])));
      differ += m > 2;
      drawn += a.rgba[k] < 250 || a.rgba[k + 1] < 250 || a.rgba[k + 2] < 250;
    }
    EXPECT_GT(drawn, a.rgba.size() / 4 / 50) << cases[i].spec << ": the object is drawn";
    EXPECT_LE(differ, a.rgba.size() / 4 / 1000)
        << cases[i].spec << " (case " << i << "): " << differ
        << " pixels differ by more than 2 levels between GL 3.3 and GLSL ES 3.00";
  }
}
