// `spacewalk trace` / `spacewalk family` on surfaces, run as a user would (SPACEWALK_BIN):
// The stable JSON keys, formats, refusal to overwrite, clear errors with non-zero exit.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run(const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string o =
      (dir / ("sw_walk_cli_out_" + std::to_string(::getpid()) + "_" + std::to_string(counter)))
          .string();
  const std::string e =
      (dir / ("sw_walk_cli_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++)))
          .string();
  const std::string cmd = std::string(SPACEWALK_BIN) + " " + args + " >" + o + " 2>" + e;
  const int status = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  CliRun r{WEXITSTATUS(status), slurp(o), slurp(e)};
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}

std::string tmpfile(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("sw_walk_cli_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

}  // namespace

TEST(WalkCli, TraceJsonHasTheDocumentedKeys) {
  const CliRun r = run("trace 'torus:R=1,r=0.4,res=40x20' --start 5:1,1,1 --angle 30 --length 3");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"dimension", "start", "end", "length", "requested_length", "crossings",
                        "vertex_hits", "stopped", "path", "path_faces", "holonomy_angle", "frame"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"face", "barycentric", "point", "direction"}) {
    EXPECT_TRUE(j["start"].contains(k)) << k;
    EXPECT_TRUE(j["end"].contains(k)) << k;
  }
  EXPECT_EQ(j["dimension"], 3);
  EXPECT_EQ(j["start"]["face"], 5);
  EXPECT_NEAR(j["start"]["barycentric"][0].get<double>(), 1.0 / 3, 1e-15);
  EXPECT_NEAR(j["length"].get<double>(), 3.0, 1e-12);
  EXPECT_EQ(j["stopped"], "length");
  EXPECT_EQ(j["path"].size(), j["path_faces"].size() + 1);
  EXPECT_EQ(j["frame"].size(), 3u);
  EXPECT_FALSE(j.contains("frames"));
  // Path length from the points equals the walked length (a straight polyline on the mesh).
  double L = 0;
  for (size_t k = 0; k + 1 < j["path"].size(); ++k) {
    double s = 0;
    for (int c = 0; c < 3; ++c)
      s += std::pow(j["path"][k + 1][c].get<double>() - j["path"][k][c].get<double>(), 2);
    L += std::sqrt(s);
  }
  EXPECT_NEAR(L, 3.0, 1e-9);
}

TEST(WalkCli, FramesDirectionStartPointAndStrategies) {
  for (int s : {1, 2, 3}) {
    const CliRun r =
        run("trace 'clifford-torus:res=24x24' --start-point 0.7071,0,0.7071,0 --direction "
            "0,1,0,0.5 --length 2 --frames --strategy " +
            std::to_string(s));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["dimension"], 4);
    ASSERT_TRUE(j.contains("frames"));
    EXPECT_EQ(j["frames"].size(), j["crossings"].get<size_t>());
    EXPECT_EQ(j["frames"][0].size(), 4u);
  }
  const CliRun sm =
      run("trace 'sphere:res=32x16' --start 10:1,2,3 --angle 0 --length 1 --mode smooth --boundary "
          "reflect");
  EXPECT_EQ(sm.code, 0) << sm.err;
}

TEST(WalkCli, FormatsAndOverwriteRefusal) {
  const std::string f = tmpfile("trace.obj");
  std::filesystem::remove(f);
  CliRun r =
      run("trace 'torus:res=30x15' --start 0:1,1,1 --angle 10 --length 1 --format obj -o " + f);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(f));
  const auto size = std::filesystem::file_size(f);
  r = run("trace 'torus:res=30x15' --start 0:1,1,1 --angle 10 --length 2 --format obj -o " + f);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("exists"), std::string::npos) << r.err;
  EXPECT_EQ(std::filesystem::file_size(f), size);  // untouched
  r = run("trace 'torus:res=30x15' --start 0:1,1,1 --angle 10 --length 2 --format obj --force -o " +
          f);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(f), size);
  std::filesystem::remove(f);
  r = run("trace 'torus:res=30x15' --start 0:1,1,1 --angle 10 --length 1 --format csv");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("path,index,face,x1,x2,x3\n", 0), 0u);
  r = run("trace 'torus:res=30x15' --start 0:1,1,1 --angle 10 --length 1 --format vect");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("VECT\n1 ", 0), 0u);
}

TEST(WalkCli, BadInputIsRefusedClearly) {
  struct Case {
    std::string args, needle;
  };
  for (const Case& c :
       {Case{"trace 'torus:res=30x15' --start 9999:1,1,1 --angle 0 --length 1", "out of range"},
        Case{"trace 'torus:res=30x15' --start 0:1,1 --angle 0 --length 1", "3 barycentrics"},
        Case{"trace 'torus:res=30x15' --start 0:a,1,1 --angle 0 --length 1", "not a finite number"},
        Case{"trace 'torus:res=30x15' --start 0:1,1,1 --length 1", "direction"},
        Case{"trace 'torus:res=30x15' --length 1 --angle 3", "start"},
        Case{"trace 'torus:res=30x15' --start 0:1,1,1 --direction 1,0 --length 1", "components"},
        Case{"trace 'plane:res=4x4' --start 0:1,1,1 --direction 0,0,1 --length 1", "perpendicular"},
        Case{"trace 'torus:res=30x15' --start 0:1,1,1 --angle 0 --length -1", "length"},
        Case{"family 'torus:res=30x15' --start 0:1,1,1 --angle 0 --length 1", "--fan"},
        Case{"family 'torus:res=30x15' --start 0:1,1,1 --angle 0 --length 1 --parallel 3",
             "spacing"}}) {
    const CliRun r = run(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(WalkCli, FamilyFanAndParallel) {
  CliRun r =
      run("family 'torus:R=1,r=0.4,res=60x30' --start 0:1,1,1 --angle 0 --fan 12 --length 2 "
          "--threads 2 --stats");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["paths"].size(), 12u);
  EXPECT_EQ(j["stats"]["threads"], 2);
  long long sum = 0;
  for (const auto& p : j["paths"]) sum += p["crossings"].get<long long>();
  EXPECT_EQ(j["stats"]["crossings"].get<long long>(), sum);
  EXPECT_NE(r.err.find("ns/crossing"), std::string::npos);
  // The CPU summed over the workers: positive, and at most the threads' share of the wall
  // time (plus the clocks' granularity).
  const double cpu = j["stats"]["worker_cpu_seconds"].get<double>();
  EXPECT_GT(cpu, 0.0);
  EXPECT_LE(cpu, 2 * j["stats"]["seconds"].get<double>() + 1e-3);
  EXPECT_NE(r.err.find("worker_cpu "), std::string::npos) << r.err;
  // Fan directions: evenly spaced all round, at the start point.
  for (size_t k = 0; k < 12; ++k) EXPECT_EQ(j["paths"][k]["start"]["face"], 0);
  r =
      run("family 'plane:size=2,res=20x20' --start-point 0,0,0 --angle 0 --parallel 5 --spacing "
          "0.1 --length 0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["paths"].size(), 5u);
  // On a plane parallel geodesics are parallel straight segments 0.1 apart.
  const auto& d0 = j["paths"][0]["start"]["direction"];
  for (size_t k = 1; k < 5; ++k) {
    const auto& dk = j["paths"][k]["start"]["direction"];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(dk[c].get<double>(), d0[c].get<double>(), 1e-12);
    double s = 0;
    for (int c = 0; c < 3; ++c)
      s += std::pow(j["paths"][k]["start"]["point"][c].get<double>() -
                        j["paths"][k - 1]["start"]["point"][c].get<double>(),
                    2);
    EXPECT_NEAR(std::sqrt(s), 0.1, 1e-12);
  }
}

// CSV/OBJ/VECT record the path alone (the engine's fast loop; no view frame), JSON also
// tracks the frame (every crossing through the general code): the two outputs of one
// family are the same paths — same faces, points within 1e-12 per unit walked (the
// engines differ in the last bits; see test_perf_equivalence) — and JSON keeps its frame.
TEST(WalkCli, FamilyCsvAndJsonAreTheSamePaths) {
  const std::string args =
      "family 'torus:R=1,r=0.4,res=80x40' --start 17:1,2,3 --angle 20 --fan 6 --length 6";
  const CliRun js = run(args);
  const CliRun cs = run(args + " --format csv");
  ASSERT_EQ(js.code, 0) << js.err;
  ASSERT_EQ(cs.code, 0) << cs.err;
  const auto j = nlohmann::json::parse(js.out);
  std::istringstream in(cs.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "path,index,face,x1,x2,x3");
  size_t rows = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 6u) << line;
    const auto& p = j["paths"][std::stoul(f[0])];
    const size_t i = std::stoul(f[1]);
    ASSERT_LT(i, p["path"].size());
    const long long face = i < p["path_faces"].size() ? p["path_faces"][i].get<long long>()
                                                      : p["end"]["face"].get<long long>();
    EXPECT_EQ(std::stoll(f[2]), face) << line;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(std::stod(f[3 + c]) - p["path"][i][c].get<double>()));
    ++rows;
  }
  size_t points = 0;
  for (const auto& p : j["paths"]) {
    points += p["path"].size();
    EXPECT_EQ(p["frame"].size(), 3u);  // JSON holds the final view frame
    EXPECT_GT(p["crossings"].get<long long>(), 50);
  }
  EXPECT_EQ(rows, points);
  EXPECT_LT(worst, 1e-12 * 6);
}
