// The viewer's UI and first views under a virtual X display (xvfb-run): the panel at UI scale
// 1 and 2 measured by ImGui (the `ui-report` script command), the inset framing the whole
// object, the status line in the words of K, and `view --help` listing every key.
#include <spacewalk/render/cut_view.hpp>
#include <spacewalk/render/image.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;
using sw::render::Image;

namespace {

fs::path dir() {
  fs::path d = fs::temp_directory_path() / ("sw_viewer_ui_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string bin() {
  return SPACEWALK_BIN;
}

bool have_xvfb() {
  return run("command -v xvfb-run >/dev/null 2>&1") == 0;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kXvfb = "xvfb-run -a -s '-screen 0 1600x1000x24' ";

// Open `spec`, run `script` (a screenshot and a ui-report are added), return the report.
json view(const std::string& spec, const std::string& script, const std::string& flags,
          const std::string& tag, Image* shot = nullptr) {
  const fs::path d = dir();
  const fs::path png = d / (tag + ".png"), rep = d / (tag + ".json"), log = d / (tag + ".log");
  std::ofstream(d / (tag + ".txt"))
      << script << "screenshot " << png.string() << "\nui-report " << rep.string() << "\n";
  const int rc =
      run(kXvfb + bin() + " view " + spec + " --script " + (d / (tag + ".txt")).string() +
          " --exit-after 1 --width 1280 --height 800 -f " + flags + " 2>" + log.string());
  EXPECT_EQ(rc, 0) << slurp(log);
  if (rc != 0) return {};
  if (shot) *shot = sw::render::read_png(png);
  return json::parse(slurp(rep));
}

}  // namespace

TEST(ViewerUi, ScaleTwoDoublesTheTextAndCutsNothing) {
  if (!have_xvfb()) GTEST_SKIP() << "no xvfb-run";
  const json a = view("spun-trefoil", "sections on\n", "--ui-scale 1", "scale1");
  const json b = view("spun-trefoil", "sections on\n", "--ui-scale 2", "scale2");
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_DOUBLE_EQ(b["font_pixels"].get<double>(), 2 * a["font_pixels"].get<double>());
  EXPECT_NEAR(b["text_height"].get<double>() / a["text_height"].get<double>(), 2.0, 0.1);
  for (const json* r : {&a, &b}) {
    EXPECT_TRUE((*r)["cut"].empty())
        << "cut off at scale " << (*r)["ui_scale"] << ": " << (*r)["cut"].dump();
    EXPECT_GT((*r)["items"].size(), 30u) << "every section's widgets were measured";
  }
  // Narrow: at scale 1 the panel leaves more than three quarters of the window to the view.
  EXPECT_LT(a["panel"]["width"].get<double>(), 0.25 * 1280);
  EXPECT_NEAR(b["panel"]["width"].get<double>() / a["panel"]["width"].get<double>(), 2.0, 0.15);
}

TEST(ViewerUi, PanelCollapsesToItsTitle) {
  if (!have_xvfb()) GTEST_SKIP() << "no xvfb-run";
  const json open = view("torus", "", "", "open");
  const json shut = view("torus", "sections off\n", "", "shut");
  ASSERT_FALSE(open.empty());
  ASSERT_FALSE(shut.empty());
  EXPECT_LT(shut["panel"]["bottom"].get<double>(), open["panel"]["bottom"].get<double>());
}

TEST(ViewerUi, InsetShowsTheWholeObject) {
  if (!have_xvfb()) GTEST_SKIP() << "no xvfb-run";
  for (const char* spec : {"spun-trefoil", "klein-bottle", "s3", "torus-knot"}) {
    Image img;
    const json r = view(spec, "ui off\n", "", std::string("inset_") + spec, &img);
    ASSERT_FALSE(r.empty()) << spec;
    const json& in = r["inset"];
    ASSERT_TRUE(in["shown"].get<bool>());
    const int x0 = in["x"], y0 = in["y"], w = in["width"], h = in["height"];
    ASSERT_GT(w, 0);
    // The inset's background is its corner pixel; anything else is the object (or its trail).
    const std::uint8_t* bg = img.pixel(x0 + 2, y0 + 2);
    size_t n = 0;
    int bx0 = x0 + w, bx1 = x0, by0 = y0 + h, by1 = y0;  // the object's pixels' bounding box
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) {
        const std::uint8_t* p = img.pixel(x, y);
        if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) <= 24)
          continue;
        ++n;
        bx0 = std::min(bx0, x), bx1 = std::max(bx1, x), by0 = std::min(by0, y),
        by1 = std::max(by1, y);
      }
    const double share = double(n) / (double(w) * h),
                 box = n ? double(bx1 - bx0 + 1) * (by1 - by0 + 1) / (double(w) * h) : 0;
    // A curve is lines: its pixels are few, but its extent must fill the inset as a
    // surface's pixels do.
    const bool curve = std::string(spec) == "torus-knot";
    EXPECT_GE(curve ? box : share, 0.10) << spec << ": pixels " << share << ", extent " << box;
    EXPECT_GE(box, 0.25) << spec << ": the object is shown at a readable size";
    EXPECT_LT(share, 0.95) << spec << ": the inset shows the object, not a close-up";
    EXPECT_TRUE(bx0 > x0 + 1 && bx1 < x0 + w - 2 && by0 > y0 + 1 && by1 < y0 + h - 2)
        << spec << ": the whole object, nothing cut at the inset's edges";
  }
}

TEST(ViewerUi, StatusLineUsesTheWordsOfK) {
  if (!have_xvfb()) GTEST_SKIP() << "no xvfb-run";
  const fs::path d = dir();
  for (auto [spec, words] : {std::pair{"torus-knot", "curve in R^3 | segment"},
                             std::pair{"torus", "surface in R^3 | triangle"},
                             std::pair{"s3", "3-manifold in R^4 | tetrahedron"}}) {
    const fs::path log = d / (std::string("status_") + spec + ".log");
    ASSERT_EQ(run(kXvfb + bin() + " view " + spec + " --exit-after 1 2>" + log.string()), 0);
    EXPECT_NE(slurp(log).find(words), std::string::npos) << slurp(log);
  }
}

TEST(ViewerUi, HelpListsEveryKeyAndScriptsCanPressThem) {
  const fs::path d = dir();
  ASSERT_EQ(run(bin() + " view --help >" + (d / "help.txt").string()), 0);
  const std::string help = slurp(d / "help.txt");
  for (const char* k : {"Up W / Down S", "PageUp", "Ctrl+Z", "Ctrl+Shift+Z", "F2", "F3", "F5",
                        "Tab", "H / ? / F1", "Esc", "[", "]", "keypad +", "gamepad", "3D mouse"})
    EXPECT_NE(help.find(k), std::string::npos) << "view --help lacks " << k;
  if (!have_xvfb()) GTEST_SKIP() << "no xvfb-run";
  // A key by its help name toggles what the help says: C turns the depth colour off on s3.
  std::ofstream(d / "keys.txt") << "key C\nkey nonsense\n";
  const fs::path log = d / "keys.log";
  EXPECT_NE(run(kXvfb + bin() + " view s3 --script " + (d / "keys.txt").string() +
                " --exit-after 1 2>" + log.string()),
            0);
  EXPECT_NE(slurp(log).find("keys.txt:2"), std::string::npos) << slurp(log);
  EXPECT_NE(slurp(log).find("no key 'nonsense'"), std::string::npos) << slurp(log);
}

TEST(ViewerUi, S3OpensCutAwayInDepthColoursWithoutGrey) {
  if (!have_xvfb()) GTEST_SKIP() << "no xvfb-run";
  Image img;
  // The walking view alone (no panel, no inset): the cut-away s3 opens with.
  const json r = view("s3", "anim 0\nui off\ninset off\nwalk 30 0.3 4\n", "", "s3cut", &img);
  ASSERT_FALSE(r.empty());
  size_t object = 0, red = 0, blue = 0, grey = 0;
  // The colour bar (top right) is not the object, nor the faint silhouette of the rest.
  const sw::render::Rgba sil = sw::render::silhouette_pixel({1, 1, 1, 1});
  auto silhouette = [&](const std::uint8_t* p) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(p[k] - int(std::lround(255 * sil[size_t(k)]))) > 1) return false;
    return true;
  };
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width * 4 / 5; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      const int R = p[0], G = p[1], B = p[2];
      if ((R > 235 && G > 235 && B > 235) || silhouette(p)) continue;  // background
      ++object;
      red += R > B + 40;
      blue += B > R + 40;
      // Blended near and far: red and blue alike, little green, neither light nor dark.
      grey += std::abs(R - B) < 20 && R > 70 && R < 200 && G < std::min(R, B) - 8;
    }
  ASSERT_GT(object, size_t(img.width) * img.height / 10) << "the cut-away is seen";
  EXPECT_GT(red, object / 20) << "far parts read red";
  EXPECT_GT(blue, object / 20) << "near parts read blue";
  EXPECT_LT(grey, object * 3 / 10) << "not a grey-purple blend";
}
