// `spacewalk trace` on curves and 3-manifolds through the real executable: the JSON keys of
// docs/curves-and-volumes.md, the stop reasons, and typed errors with a non-zero exit.
#include <spacewalk/core/linalg.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

struct Run {
  int rc;
  std::string out;
};

Run run(const std::string& args) {
  const std::string cmd = std::string(SPACEWALK_BIN) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, ""};
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

sw::Mat to_mat(const nlohmann::json& j) {
  sw::Mat m(j.size(), j.size());
  for (size_t i = 0; i < j.size(); ++i)
    for (size_t k = 0; k < j[i].size(); ++k) m(i, k) = j[i][k].get<double>();
  return m;
}

void expect_trace_keys(const nlohmann::json& j) {
  for (const char* k : {"dimension", "start", "end", "length", "requested_length", "crossings",
                        "vertex_hits", "stopped", "path", "path_faces", "holonomy_angle", "frame"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"face", "barycentric", "point", "direction"}) {
    EXPECT_TRUE(j["start"].contains(k)) << k;
    EXPECT_TRUE(j["end"].contains(k)) << k;
  }
  EXPECT_EQ(j["path"].size(), j["path_faces"].size() + 1);
}

}  // namespace

TEST(TraceCurveCli, HelixFrenetJson) {
  auto r = run("trace helix --start 0:0.5 --length 3 --frenet --frames");
  ASSERT_EQ(r.rc, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  expect_trace_keys(j);
  EXPECT_EQ(j["stopped"], "length");
  EXPECT_NEAR(j["length"].get<double>(), 3.0, 1e-9);
  EXPECT_EQ(j["dimension"], 3);
  EXPECT_EQ(j["frames"].size(), j["crossings"].get<size_t>());
  for (const auto& f : j["frames"]) EXPECT_LT(sw::orthonormality_error(to_mat(f)), 1e-12);
  EXPECT_TRUE(j["holonomy_angle"].is_null());
}

TEST(TraceCurveCli, BackwardsStopsAtTheOpenEnd) {
  auto r = run("trace helix --start 0:0.5 --length -1 --curve-mode 3d-2d");
  ASSERT_EQ(r.rc, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["stopped"], "end");
  EXPECT_LT(j["length"].get<double>(), 0.0);
  EXPECT_GT(j["length"].get<double>(), -1.0);
  EXPECT_NEAR(j["end"]["barycentric"][1].get<double>(), 0.0, 1e-12);
}

TEST(TraceCurveCli, BadInputIsATypedErrorWithNonZeroExit) {
  for (const char* a :
       {"trace helix --start 0:1.5 --length 1", "trace helix --start 99999:0.5 --length 1",
        "trace helix --start 0:0.5,0.5,0.5 --length 1",
        "trace helix --start 0:0.5 --length 1 --curve-mode 2d-tangent --frenet",
        "trace s3 --start 0:0.25,0.25,0.25 --direction 1,0,0,0 --length 1",
        "trace s3 --start 0:0.25,0.25,0.25,0.25 --length 1",
        "trace s3 --start 0:0.25,0.25,0.25,0.25 --direction 1,0,0 --length 1"}) {
    auto r = run(a);
    EXPECT_NE(r.rc, 0) << a;
    EXPECT_NE(r.out.find("error"), std::string::npos) << a << ": " << r.out;
  }
}

TEST(TraceVolumeCli, S3AndOctopus) {
  auto r = run("trace s3 --start 0:0.25,0.25,0.25,0.25 --direction 0.3,-0.7,0.55,0.2 --length 2");
  ASSERT_EQ(r.rc, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  expect_trace_keys(j);
  EXPECT_EQ(j["stopped"], "length");
  EXPECT_EQ(j["dimension"], 4);
  EXPECT_EQ(j["start"]["barycentric"].size(), 4u);
  EXPECT_LT(sw::orthonormality_error(to_mat(j["frame"])), 1e-12);
  const std::string oct =
      std::string(SPACEWALK_TEST_DIR) + "/data/libigl-tutorial-data/octopus-low.mesh";
  r = run("trace " + oct + " --start 5:0.25,0.25,0.25,0.25 --direction 0.3,-0.5,0.81 --length 100");
  ASSERT_EQ(r.rc, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["stopped"], "boundary");
  EXPECT_LT(j["length"].get<double>(), 100.0);
}

TEST(TraceVolumeCli, OutputFileIsNotOverwrittenWithoutForce) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("sw_curve_cli_out-" + std::to_string(getpid()) + ".json");
  { std::ofstream(path) << "keep"; }
  auto r = run("trace helix --start 0:0.5 --length 1 -o " + path.string());
  EXPECT_NE(r.rc, 0);
  std::string content;
  {
    std::ifstream in(path);
    std::getline(in, content);
  }
  EXPECT_EQ(content, "keep");
  r = run("trace helix --start 0:0.5 --length 1 --force -o " + path.string());
  EXPECT_EQ(r.rc, 0) << r.out;
  std::ifstream in(path);
  auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["stopped"], "length");
  std::filesystem::remove(path);
}

// Vertex-frame control (§4) on a curve: the same path as facet control, every frame a
// rotation with row x along the tangent walked, and frames that change little from one vertex
// to the next (interpolated, not turned at the vertices).
TEST(TraceCurveCli, VertexFramesModeKeepsThePathAndFollowsTheTangent) {
  const auto facet = run("trace torus-knot --start 0:0.5 --length 3 --frames");
  const auto frames = run("trace torus-knot --start 0:0.5 --length 3 --frames --mode frames");
  ASSERT_EQ(facet.rc, 0) << facet.out;
  ASSERT_EQ(frames.rc, 0) << frames.out;
  const auto a = nlohmann::json::parse(facet.out), b = nlohmann::json::parse(frames.out);
  EXPECT_EQ(a["path"], b["path"]);
  const sw::Mat f = to_mat(b["frame"]);
  EXPECT_LT((f * f.transpose() - sw::Mat::Identity(f.rows(), f.cols())).norm(), 1e-12);
  EXPECT_NEAR(f.determinant(), 1.0, 1e-12);
  sw::Vec dir(f.cols());
  for (int i = 0; i < dir.size(); ++i) dir[i] = b["end"]["direction"][i];
  EXPECT_GT(f.row(0).dot(dir), 0.999);
  ASSERT_GT(b["frames"].size(), 100u);
  double worst = 0;
  for (size_t i = 1; i < b["frames"].size(); ++i)
    worst = std::max(worst, (to_mat(b["frames"][i]) - to_mat(b["frames"][i - 1])).norm());
  EXPECT_LT(worst, 0.1);  // facet control turns by the full vertex angle instead
  const auto smooth = run("trace torus-knot --start 0:0.5 --length 3 --mode smooth");
  EXPECT_NE(smooth.rc, 0);
  EXPECT_NE(smooth.out.find("a curve walks in facet or frames mode"), std::string::npos);
}
