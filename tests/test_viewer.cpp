// The viewer under a virtual X display (xvfb-run) and the headless commands, end to end
// through the built `spacewalk` executable; images checked pixel by pixel.
#include <spacewalk/render/image.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using sw::render::Image;

namespace {

fs::path dir() {
  fs::path d = fs::temp_directory_path() / ("sw_viewer_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

int run(const std::string& cmd) {
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string bin() {
  return SPACEWALK_BIN;
}
bool have_xvfb() {
  return run("command -v xvfb-run >/dev/null 2>&1") == 0;
}
bool have_egl() {
  static int ok = -1;
  if (ok < 0)
    ok = run(bin() + " render torus:res=8x4 -q -f -o " + (dir() / "probe.png").string() +
             " >/dev/null 2>&1") == 0;
  return ok == 1;
}

bool background(const std::uint8_t* p) {
  return p[0] > 245 && p[1] > 245 && p[2] > 245;
}
bool marker_red(const std::uint8_t* p) {
  return p[0] > 170 && p[1] < 90 && p[2] < 90;
}

// Pixels of the interest-point marker (red cross) within r pixels of the centre.
int marker_pixels_near_centre(const Image& img, int r) {
  int n = 0;
  for (int y = img.height / 2 - r; y <= img.height / 2 + r; ++y)
    for (int x = img.width / 2 - r; x <= img.width / 2 + r; ++x) n += marker_red(img.pixel(x, y));
  return n;
}

double object_fraction(const Image& img) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += !background(img.pixel(x, y));
  return double(n) / (double(img.width) * img.height);
}

// Fraction of dark pixels (the ImGui panel's dark window background) in a rectangle.
double dark_fraction(const Image& img, int x0, int y0, int x1, int y1) {
  size_t n = 0, all = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++all) {
      auto p = img.pixel(x, y);
      n += p[0] < 60 && p[1] < 60 && p[2] < 60;
    }
  return double(n) / double(all);
}

}  // namespace

TEST(Viewer, ScriptedSessionUnderXvfbWalksTogglesAndWritesScreenshots) {
  if (!have_xvfb())
    GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh installs it)";
  fs::path d = dir();
  for (auto f : {"ui.png", "noui.png", "final.png"}) fs::remove(d / f);
  std::ofstream(d / "session.txt") << "anim 0\n"
                                      "walk 90 0.8 8\n"
                                      "orientation treadmill\n"
                                      "shading smooth\n"
                                      "walk 0 0.5 5\n"
                                      "screenshot "
                                   << (d / "ui.png").string()
                                   << "\n"
                                      "ui off\n"
                                      "orientation screen\n"
                                      "screenshot "
                                   << (d / "noui.png").string()
                                   << "\n"
                                      "ui on\n";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x800x24' " + bin() +
                          " view torus --script " + (d / "session.txt").string() +
                          " --screenshot " + (d / "final.png").string() +
                          " --exit-after 3 --width 800 --height 600 --shots " + d.string() + " 2>" +
                          (d / "viewer.log").string();
  ASSERT_EQ(run(cmd), 0) << "viewer failed; log in " << (d / "viewer.log");
  for (auto f : {"ui.png", "noui.png", "final.png"}) {
    ASSERT_TRUE(fs::exists(d / f)) << f;
    Image img = sw::render::read_png(d / f);
    EXPECT_EQ(img.width, 800) << f;
    EXPECT_EQ(img.height, 600) << f;
    EXPECT_GT(object_fraction(img), 0.15) << f << ": object pixels present";
    EXPECT_GE(marker_pixels_near_centre(img, 14), 20) << f << ": marker at the centre";
  }
  // The panel (top left) is visible with the UI and absent without it.
  Image ui = sw::render::read_png(d / "ui.png"), noui = sw::render::read_png(d / "noui.png");
  EXPECT_GT(dark_fraction(ui, 15, 40, 270, 200), 0.5) << "UI panel visible";
  EXPECT_LT(dark_fraction(noui, 15, 40, 270, 200), 0.1) << "no UI panel";
}

// §2, Figure 1: a walked curve also shows its 1D-screen scanline strip along the bottom: the
// walker's segment (yellow) and the interest point (red) at its centre, nearby segments in blue.
TEST(Viewer, CurveShowsTheOneDimensionalScanline) {
  if (!have_xvfb())
    GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh installs it)";
  fs::path d = dir();
  fs::remove(d / "curve.png");
  std::ofstream(d / "curve.txt") << "anim 0\nwalk 0 0.5 5\nscreenshot "
                                 << (d / "curve.png").string() << "\n";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1280x800x24' " + bin() +
                          " view torus-knot --script " + (d / "curve.txt").string() +
                          " --exit-after 2 --width 800 --height 600 2>" +
                          (d / "curve.log").string();
  ASSERT_EQ(run(cmd), 0) << "viewer failed; log in " << (d / "curve.log");
  Image img = sw::render::read_png(d / "curve.png");
  // The strip (26 px high) lies across the lower half, above the inset: the row with a yellow
  // centre and the most blue (the walked curve's own highlight is yellow too, but not blue).
  int yellow = 0, blue = 0;
  for (int y = img.height / 2; y < img.height; ++y) {
    int row_yellow = 0, row_blue = 0;
    for (int x = 0; x < img.width; ++x) {
      auto p = img.pixel(x, y);
      const bool is_yellow = p[0] > 200 && p[1] > 170 && p[2] < 90;
      row_yellow += is_yellow && std::abs(x - img.width / 2) <= 12;
      row_blue += p[2] > 150 && p[0] < p[2] && !is_yellow;
    }
    if (row_yellow > 0 && row_blue > blue) yellow = row_yellow, blue = row_blue;
  }
  EXPECT_GT(yellow, 0) << "the walker's segment sits at the centre of the scanline";
  EXPECT_GT(blue, 20) << "neighbouring segments projected on the scanline";
}

// The viewer survives resizes (tiny and large), minimise / restore, a gamepad that
// is lost mid-walk, an empty mesh and a million-triangle mesh. The pad is the script's
// `gamepad` command, read through the same mapping as a real pad (Xvfb has no joystick).
TEST(Viewer, SurvivesResizeMinimiseLostGamepadEmptyAndHugeMeshes) {
  if (!have_xvfb())
    GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh installs it)";
  fs::path d = dir() / "survive";
  fs::remove_all(d);
  fs::create_directories(d);
  auto shot = [&](const char* f) { return (d / f).string(); };
  std::ofstream(d / "s.txt")
      << "anim 0\nui off\n"
      << "screenshot " << shot("pad0.png") << "\n"
      << "gamepad 0.9 0 0 0\nframes 20\n"  // left stick right: walk
      << "gamepad none\nframes 10\n"       // the pad is lost
      << "screenshot " << shot("pad1.png") << "\nframes 10\n"
      << "screenshot " << shot("pad2.png") << "\n"
      << "window 320 200\nscreenshot " << shot("small.png") << "\n"
      << "window 1500 900\nscreenshot " << shot("big.png") << "\n"
      << "iconify\nframes 5\nrestore\nframes 5\n"
      << "window 640 480\nscreenshot " << shot("back.png") << "\n"
      << "gamepad 0 0 0 0 -1 -1 1\nframes 3\ngamepad none\nframes 2\n";  // A: push
  const std::string xvfb = "xvfb-run -a -s '-screen 0 1280x800x24' ";
  ASSERT_EQ(run(xvfb + bin() + " view torus --script " + (d / "s.txt").string() +
                " --exit-after 2 --width 640 --height 480 2>" + (d / "log").string()),
            0)
      << "log in " << d / "log";
  const struct {
    const char* file;
    int w, h;
  } sizes[] = {{"pad0.png", 640, 480},
               {"pad1.png", 640, 480},
               {"small.png", 320, 200},
               {"big.png", 1500, 900},
               {"back.png", 640, 480}};
  for (const auto& s : sizes) {
    ASSERT_TRUE(fs::exists(d / s.file)) << s.file;
    Image img = sw::render::read_png(d / s.file);
    EXPECT_EQ(img.width, s.w) << s.file;
    EXPECT_EQ(img.height, s.h) << s.file;
    EXPECT_GT(object_fraction(img), 0.15) << s.file;
    EXPECT_GE(marker_pixels_near_centre(img, 14), 20) << s.file << ": marker at the centre";
  }
  // The pad walked the torus (the trail and the view changed), then, lost, moved nothing.
  Image p0 = sw::render::read_png(d / "pad0.png"), p1 = sw::render::read_png(d / "pad1.png"),
        p2 = sw::render::read_png(d / "pad2.png");
  size_t changed = 0;
  for (size_t i = 0; i < p0.rgba.size(); ++i) changed += p0.rgba[i] != p1.rgba[i];
  EXPECT_GT(changed, 1000u) << "the gamepad moved the walker";
  EXPECT_EQ(p1.rgba, p2.rgba) << "nothing moves once the pad is lost";
  std::ifstream log(d / "log");
  std::string all((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("end: torus | surface in R^3 | triangle"), std::string::npos) << all;
  EXPECT_NE(all.find("| push facet"), std::string::npos) << "the A button toggles push: " << all;

  // An empty mesh: a clear message naming the file, exit 1, no window left behind.
  std::ofstream(d / "empty.off") << "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(run(xvfb + bin() + " view " + (d / "empty.off").string() + " --exit-after 1 2>" +
                (d / "empty.log").string()),
            1);
  std::ifstream elog(d / "empty.log");
  std::string emsg((std::istreambuf_iterator<char>(elog)), std::istreambuf_iterator<char>());
  EXPECT_NE(emsg.find((d / "empty.off").string() + ": the mesh has no simplices"),
            std::string::npos)
      << emsg;

  // A million triangles: it walks (on the decimated mesh while moving) and the shot is whole.
  std::ofstream(d / "big.txt") << "anim 0\nui off\nwalk 0 0.3 6\nscreenshot " << shot("huge.png")
                               << "\n";
  ASSERT_EQ(run(xvfb + bin() + " view torus:res=1000x500 --script " + (d / "big.txt").string() +
                " --exit-after 2 --width 640 --height 480 2>" + (d / "big.log").string()),
            0);
  Image huge = sw::render::read_png(d / "huge.png");
  EXPECT_GT(object_fraction(huge), 0.15);
  EXPECT_GE(marker_pixels_near_centre(huge, 14), 20);
}

TEST(Viewer, WithoutADisplayExplainsAndPointsToRender) {
  fs::path d = dir();
  const int rc = run("env -u DISPLAY -u WAYLAND_DISPLAY " + bin() + " view torus 2>" +
                     (d / "nodisplay.log").string());
  EXPECT_EQ(rc, 3);
  std::ifstream in(d / "nodisplay.log");
  std::string log((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(log.find("no display"), std::string::npos) << log;
  EXPECT_NE(log.find("spacewalk render"), std::string::npos) << log;
}

TEST(Headless, RenderCommandWritesAnImageAndNeverOverwrites) {
  if (!have_egl()) GTEST_SKIP() << "no headless OpenGL (EGL) here";
  fs::path d = dir(), out = d / "torus.png";
  fs::remove(out);
  ASSERT_EQ(run(bin() + " render torus --size 320x240 -q -o " + out.string()), 0);
  Image img = sw::render::read_png(out);
  EXPECT_EQ(img.width, 320);
  EXPECT_GT(object_fraction(img), 0.1);
  EXPECT_NE(run(bin() + " render torus -q -o " + out.string() + " 2>/dev/null"), 0)
      << "must refuse to overwrite";
  EXPECT_EQ(run(bin() + " render torus -q -f -o " + out.string()), 0);
  EXPECT_NE(run(bin() + " render torus --size 0x5 -q -f -o " + out.string() + " 2>/dev/null"), 0);
  EXPECT_NE(run(bin() + " render no-such-shape-or-file -q -f -o " + out.string() + " 2>/dev/null"),
            0);
}

TEST(Headless, AllSixFiguresAreProduced) {
  if (!have_egl()) GTEST_SKIP() << "no headless OpenGL (EGL) here";
  fs::path d = dir() / "figures";
  fs::remove_all(d);
  ASSERT_EQ(run(bin() + " figure all --size 480x360 -q -o " + d.string()), 0);
  for (auto id : {"8a", "8b", "9a", "9b", "10a", "10b"}) {
    fs::path p = d / (std::string("figure-") + id + ".png");
    ASSERT_TRUE(fs::exists(p)) << p;
    Image img = sw::render::read_png(p);
    const double f = object_fraction(img);
    const bool surface = std::string(id).back() == 'a';
    // Panels a show the surface; panels b only the paths (far fewer pixels).
    if (surface)
      EXPECT_GT(f, 0.08) << id;
    else
      EXPECT_GT(f, 0.005) << id;
    if (surface) {
      EXPECT_LT(f, 0.95) << id;
    }
  }
  // Panel b has far fewer object pixels than panel a (the surface is gone).
  EXPECT_LT(object_fraction(sw::render::read_png(d / "figure-8b.png")),
            0.6 * object_fraction(sw::render::read_png(d / "figure-8a.png")));
  // 9a is coloured by 4D depth: both blue (near) and red (far) surface pixels are present.
  Image f9 = sw::render::read_png(d / "figure-9a.png");
  int blue = 0, red = 0;
  for (int y = 0; y < f9.height; ++y)
    for (int x = 0; x < f9.width * 3 / 4; ++x) {
      auto p = f9.pixel(x, y);
      blue += p[2] > p[0] + 50;
      red += p[0] > p[2] + 50 && p[1] < 120;
    }
  EXPECT_GT(blue, 200);
  EXPECT_GT(red, 200);
}

TEST(Headless, WalkScriptWritesNumberedFrames) {
  if (!have_egl()) GTEST_SKIP() << "no headless OpenGL (EGL) here";
  fs::path d = dir() / "walk";
  fs::remove_all(d);
  std::ofstream(dir() / "walk.txt")
      << "walk 90 0.4 4\nmode smooth\nwalk 0 0.2 2\ndepth on\nframes 1\n";
  ASSERT_EQ(run(bin() + " walk torus --script " + (dir() / "walk.txt").string() +
                " --size 200x150 --no-mp4 -q -o " + d.string()),
            0);
  int frames = 0;
  for (auto& e : fs::directory_iterator(d)) frames += e.path().extension() == ".png";
  EXPECT_GE(frames, 8);
  Image last = sw::render::read_png(d / "frame-0000.png");
  EXPECT_GE(marker_pixels_near_centre(last, 8), 8);
  // A bad script fails with file:line before anything is written.
  std::ofstream(dir() / "bad.txt") << "walk 90 0.4\njump\n";
  EXPECT_NE(run(bin() + " walk torus --script " + (dir() / "bad.txt").string() + " -q -o " +
                (dir() / "walk2").string() + " 2>" + (dir() / "bad.log").string()),
            0);
  std::ifstream in(dir() / "bad.log");
  std::string log((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(log.find("bad.txt:2:"), std::string::npos) << log;
}

namespace {

bool arrow_red(const std::uint8_t* p) {  // the force arrow (and the touching probe ring)
  return p[0] > 200 && p[1] > 40 && p[1] < 110 && p[2] > 20 && p[2] < 90;
}

/// The last row of a CSV as numbers by column name.
std::map<std::string, double> last_row(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::map<std::string, double> row;
  std::stringstream hs(header), ls(last);
  for (std::string name, value; std::getline(hs, name, ',') && std::getline(ls, value, ',');)
    row[name] = std::stod(value);
  return row;
}

/// Direction (unit, image coordinates: y down) of the longest red stroke in the image, from
/// its tail to its head (the end with the filled arrowhead), ignoring the interest-point
/// marker at the centre. Empty when there is none.
std::optional<std::pair<double, double>> arrow_direction(const Image& img) {
  const int w = img.width, h = img.height;
  std::vector<int> label(size_t(w) * h, -1);
  std::vector<std::vector<std::pair<int, int>>> parts;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (label[size_t(y) * w + x] >= 0 || !arrow_red(img.pixel(x, y))) continue;
      if (std::hypot(x - w / 2, y - h / 2) < 25) continue;  // the red cross at P
      std::vector<std::pair<int, int>> part, stack{{x, y}};
      label[size_t(y) * w + x] = int(parts.size());
      while (!stack.empty()) {
        auto [cx, cy] = stack.back();
        stack.pop_back();
        part.push_back({cx, cy});
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            int& l = label[size_t(ny) * w + nx];
            if (l >= 0 || !arrow_red(img.pixel(nx, ny))) continue;
            l = int(parts.size());
            stack.push_back({nx, ny});
          }
      }
      parts.push_back(std::move(part));
    }
  // The arrow: the most elongated stroke (the probe's ring is round).
  const std::vector<std::pair<int, int>>* best = nullptr;
  double best_len = 0, ax = 0, ay = 0, mx = 0, my = 0;
  for (const auto& part : parts) {
    if (part.size() < 30) continue;
    double sx = 0, sy = 0;
    for (auto [x, y] : part) sx += x, sy += y;
    sx /= double(part.size()), sy /= double(part.size());
    double cxx = 0, cxy = 0, cyy = 0;
    for (auto [x, y] : part) {
      cxx += (x - sx) * (x - sx), cxy += (x - sx) * (y - sy), cyy += (y - sy) * (y - sy);
    }
    const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
    const double l1 = 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    const double l2 = tr - l1;
    if (l1 < 9 * std::max(l2, 1.0)) continue;  // not a stroke
    if (l1 > best_len) {
      best_len = l1, best = &part, mx = sx, my = sy;
      const double ex = std::abs(cxy) > 1e-12 ? l1 - cyy : 1.0,
                   ey = std::abs(cxy) > 1e-12 ? cxy : 0.0;
      const double n = std::hypot(ex, ey);
      ax = ex / n, ay = ey / n;
    }
  }
  if (!best) return std::nullopt;
  // The head is the heavier end: more pixels within 10 px of that extreme.
  double lo = 1e9, hi = -1e9;
  for (auto [x, y] : *best) {
    const double t = (x - mx) * ax + (y - my) * ay;
    lo = std::min(lo, t), hi = std::max(hi, t);
  }
  int at_lo = 0, at_hi = 0;
  for (auto [x, y] : *best) {
    const double t = (x - mx) * ax + (y - my) * ay;
    at_lo += t<lo + 10, at_hi += t> hi - 10;
  }
  if (at_lo > at_hi) ax = -ax, ay = -ay;
  return std::make_pair(ax, ay);
}

}  // namespace

// §5: the force arrow on screen points where the logged force points (view x right, y up),
// whatever the force's component along the line of sight (a perspective drawing of the
// arrow's two ends splays a force towards the eye outwards from the centre).
TEST(Viewer, HapticForceArrowPointsAlongTheLoggedForce) {
  if (!have_xvfb())
    GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh installs it)";
  const fs::path d = dir();
  std::ofstream(d / "arrow.txt") << "frames 40\n";
  // Pressing into the torus beside P, where its surface slopes: the barrier pushes back along
  // the tilted normal, mostly towards the eye.
  for (const char* at : {"0.3 0.0", "0.2 0.2", "-0.25 0.15"}) {
    std::ofstream(d / "probe.txt")
        << "0 " << at << " -0.3\n1 " << at << " 0.4\n3 " << at << " 0.4\n";
    fs::remove(d / "arrow.png");
    fs::remove(d / "force.csv");
    const std::string cmd =
        "xvfb-run -a -s '-screen 0 1280x800x24' " + bin() + " view torus --haptic static --probe " +
        (d / "probe.txt").string() + " --haptic-log " + (d / "force.csv").string() + " --script " +
        (d / "arrow.txt").string() + " --screenshot " + (d / "arrow.png").string() +
        " --exit-after 2 --width 800 --height 600 2>" + (d / "viewer.log").string();
    ASSERT_EQ(run(cmd), 0) << at << ": viewer failed; log in " << (d / "viewer.log");
    const auto row = last_row(d / "force.csv");
    ASSERT_EQ(row.at("touching"), 1) << at;
    const double fx = row.at("force_x"), fy = row.at("force_y");
    const double lateral = std::hypot(fx, fy);
    ASSERT_GT(lateral, 0.5) << at << ": the test needs a sideways force";
    ASSERT_GT(std::abs(row.at("force_z")), lateral) << at << ": and one mostly along the gaze";
    const auto dir = arrow_direction(sw::render::read_png(d / "arrow.png"));
    ASSERT_TRUE(dir) << at << ": no arrow found in " << (d / "arrow.png");
    // Image y grows downwards; view y upwards.
    const double angle =
        std::atan2(fx * dir->second - (-fy) * dir->first, fx * dir->first + (-fy) * dir->second);
    // (Drawn from the projected ends, the arrow is 5° and 7° off in the last two.)
    EXPECT_LT(std::abs(angle) * 180 / M_PI, 3.0)
        << at << ": arrow (" << dir->first << ", " << dir->second << ") on screen, force (" << fx
        << ", " << fy << ") in the log";
  }
}
