// `spacewalk walk MESH --script FILE -o DIR` writes DIR/state.json, the final view state;
// a straight scripted drag ends where `spacewalk trace` of the same start and direction
// ends (the viewer, the scripts and the CLI drive one walker), for a surface in R^3, the
// Klein bottle in R^4, the icosahedron through its vertices, a curve and the 3-sphere.
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/open.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "sanitizer.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double kAgree = 1e-9;  // scripted drag vs trace: one geodesic, round-off apart

struct CliResult {
  int rc;
  std::string out;
};

/// A shell command line, stdout and stderr together.
CliResult run_line(const std::string& line) {
  const std::string cmd = "(" + line + ") 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, ""};
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

CliResult run(const std::string& args) {
  return run_line(std::string(SPACEWALK_BIN) + " " + args);
}

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("spacewalk-walk-state-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Run `script` on `mesh` headless; \return the parsed DIR/state.json.
json walk_state(const std::string& mesh, const std::string& script, const std::string& name) {
  const fs::path d = scratch(name);
  std::ofstream(d / "s.txt") << script;
  const CliResult r = run("walk " + mesh + " --script " + (d / "s.txt").string() + " -o " +
                          (d / "out").string() + " --size 64x48 --no-mp4 -q");
  EXPECT_EQ(r.rc, 0) << r.out;
  std::ifstream in(d / "out" / "state.json");
  EXPECT_TRUE(in.good()) << "no state.json for " << mesh;
  json j = json::parse(in, nullptr, false);
  fs::remove_all(d);
  return j;
}

sw::Vec vec(const json& j) {
  sw::Vec v(j.size());
  for (size_t i = 0; i < j.size(); ++i) v[sw::Index(i)] = j[i].get<double>();
  return v;
}

/// The numbers of v separated by spaces, each with all its digits.
std::string spaced(const sw::Vec& v) {
  std::string s;
  char b[40];
  for (sw::Index i = 0; i < v.size(); ++i) {
    std::snprintf(b, sizeof b, "%s%.17g", i ? " " : "", v[i]);
    s += b;
  }
  return s;
}

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// `trace` from (simplex, bary) with `dir` (empty: a curve's forward tangent) for `length`.
json trace(const std::string& mesh, sw::Index simplex, const std::string& bary, const sw::Vec& dir,
           double length) {
  std::string args = "trace " + mesh + " --start " + std::to_string(simplex) + ":" + bary +
                     " --length " + num(length) + " --format json";
  if (dir.size()) args += " --direction " + spaced(dir);
  const CliResult r = run(args);
  EXPECT_EQ(r.rc, 0) << args << "\n" << r.out;
  return json::parse(r.out, nullptr, false);
}

/// The state before any step (the script only places the walker).
json placed(const std::string& mesh, sw::Index simplex, const std::string& bary_spaced,
            const std::string& name) {
  return walk_state(mesh, "anim 0\nstart " + std::to_string(simplex) + " " + bary_spaced + "\n",
                    name + "-0");
}

/// A drag at screen angle `deg` of `length` in `steps` steps vs the trace in that direction.
void expect_drag_is_trace(const std::string& mesh, sw::Index simplex, const std::string& bary,
                          double deg, double length, int steps, const std::string& name) {
  std::string spaced = bary;
  for (auto& c : spaced)
    if (c == ',') c = ' ';
  const json s0 = placed(mesh, simplex, spaced, name);
  ASSERT_TRUE(s0.contains("rotation")) << s0.dump();
  ASSERT_TRUE(s0.contains("point"));
  const sw::Vec x = vec(s0["rotation"][0]), y = vec(s0["rotation"][1]);
  const double a = deg * M_PI / 180;
  const sw::Vec dir = std::cos(a) * x + std::sin(a) * y;
  const json s1 = walk_state(mesh,
                             "anim 0\nstart " + std::to_string(simplex) + " " + spaced + "\nwalk " +
                                 num(deg) + " " + num(length) + " " + std::to_string(steps) + "\n",
                             name + "-1");
  ASSERT_TRUE(s1.contains("point")) << s1.dump();
  const json t = trace(mesh, simplex, bary, dir, length);
  ASSERT_EQ(t["stopped"], "length") << t.dump().substr(0, 400);
  const sw::Vec p = vec(s1["point"]), q = vec(t["end"]["point"]);
  EXPECT_LT((p - q).norm(), kAgree)
      << mesh << ": walk " << p.transpose() << " trace " << q.transpose();
  EXPECT_EQ(s1["face"], t["end"]["face"]) << mesh;
  // The state names the mesh and the settings it was walked with.
  EXPECT_EQ(s1["mesh"], mesh);
  EXPECT_TRUE(s1.contains("settings"));
  EXPECT_GT((p - vec(s0["point"])).norm(), 0.1 * length);  // it did move
}

TEST(WalkState, StraightDragOnTheTorusIsTheTrace) {
  expect_drag_is_trace("torus", 5, "0.2,0.3,0.5", 90, 2.5, 25, "torus");
}

TEST(WalkState, StraightDragOnTheKleinBottleInR4IsTheTrace) {
  expect_drag_is_trace("klein-bottle", 11, "0.5,0.25,0.25", 30, 2.0, 20, "klein");
}

TEST(WalkState, StraightDragOnTheThreeSphereIsTheTrace) {
  expect_drag_is_trace("s3", 3, "0.1,0.2,0.3,0.4", 90, 1.5, 15, "s3");
}

TEST(WalkState, StraightDragThroughIcosahedronVerticesIsTheTrace) {
  // From face 0's centroid towards its vertex 0: the geodesic runs through vertices, where
  // a frame that does not keep the heading would turn the drag.
  const auto c = sw::open_mesh("icosphere:subdiv=0");
  ASSERT_EQ(c.simplex_dimension(), 2);
  const json s0 = placed("icosphere:subdiv=0", 0, "1 1 1", "ico");
  const sw::Vec x = vec(s0["rotation"][0]), y = vec(s0["rotation"][1]);
  const sw::Vec to_vertex = c.position(c.simplex(0)[0]) - vec(s0["point"]);
  const double deg = std::atan2(y.dot(to_vertex), x.dot(to_vertex)) * 180 / M_PI;
  expect_drag_is_trace("icosphere:subdiv=0", 0, "1,1,1", deg, 3.0, 31, "ico");
  const json t = trace("icosphere:subdiv=0", 0, "1,1,1", to_vertex.normalized(), 3.0);
  EXPECT_GE(t["vertex_hits"].get<int>(), 1);
}

TEST(WalkState, CurveDragIsTheTrace) {
  // The curve's slider is screen x; `trace` walks the forward tangent.
  const json s1 = walk_state("torus-knot", "anim 0\nstart 3 0.5 0.5\nwalk 0 2.0 20\n", "curve");
  ASSERT_TRUE(s1.contains("point"));
  const json t = trace("torus-knot", 3, "0.5", sw::Vec(), 2.0);
  EXPECT_LT((vec(s1["point"]) - vec(t["end"]["point"])).norm(), kAgree);
  EXPECT_EQ(s1["face"], t["end"]["face"]);
}

TEST(WalkState, AWalkLineOverTheBudgetIsRefusedBeforeItsFirstStep) {
  // `walk 90 1e9 10` is ten steps of 1e8: the line is held to the budget as one walk and
  // refused before the first step, in 1 GiB of address space (headless EGL included; walked,
  // it would grow to gigabytes before any step ended).
  const fs::path d = scratch("budget");
  std::ofstream(d / "s.txt") << "anim 0\nwalk 90 1e9 10\n";
  const CliResult r =
      run_line(std::string("sh -c '") + (kUnderAsan ? "" : "ulimit -v 1048576; ") + "exec " +
               std::string(SPACEWALK_BIN) + " walk torus --script " + (d / "s.txt").string() +
               " -o " + (d / "out").string() + " --size 64x48 --no-mp4 -q'");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("s.txt:2: walk: over the crossing budget: this walk of length 1e+09 "
                       "would make about"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("more than max-crossings 1000000 (raise it, or walk less)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d / "out" / "frame-0000.png")) << "not a single step was walked";
  // Raised in the script, the same line walks (a shorter one, to keep the test quick).
  std::ofstream(d / "t.txt") << "anim 0\nmax-crossings 2000000000\nwalk 90 50 2\n";
  const CliResult ok = run("walk torus --script " + (d / "t.txt").string() + " -o " +
                           (d / "out2").string() + " --size 64x48 --no-mp4 -q");
  EXPECT_EQ(ok.rc, 0) << ok.out;
  fs::remove_all(d);
}

TEST(WalkState, AnExistingStateIsNotOverwrittenWithoutForce) {
  const fs::path d = scratch("force");
  std::ofstream(d / "s.txt") << "anim 0\nwalk 0 0.1 1\n";
  fs::create_directories(d / "out");
  std::ofstream(d / "out" / "state.json") << "mine\n";
  const std::string base = "walk torus --script " + (d / "s.txt").string() + " -o " +
                           (d / "out").string() + " --size 64x48 --no-mp4 -q";
  const CliResult r = run(base);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.out.find("state.json"), std::string::npos) << r.out;
  std::ifstream in(d / "out" / "state.json");
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "mine");
  EXPECT_FALSE(fs::exists(d / "out" / "frame-0000.png"));  // refused before any frame
  EXPECT_EQ(run(base + " --force").rc, 0);
  fs::remove_all(d);
}

}  // namespace
