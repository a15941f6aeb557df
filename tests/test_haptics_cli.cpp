// `spacewalk haptic`, run as a user would (SPACEWALK_BIN): the log's content follows the
// physics of the probe script; bad input gets one clear line and a non-zero exit; logs are
// never overwritten without --force.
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

std::string tmpfile(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("sw_haptic_cli_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string slurp(const std::string& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

CliRun run(const std::string& args) {
  static int counter = 0;
  const std::string o = tmpfile("out" + std::to_string(counter)),
                    e = tmpfile("err" + std::to_string(counter++));
  const std::string cmd = std::string(SPACEWALK_BIN) + " " + args + " >" + o + " 2>" + e;
  const int status = std::system(cmd.c_str());
  CliRun r{WEXITSTATUS(status), slurp(o), slurp(e)};
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string p = tmpfile(name);
  std::ofstream(p) << text;
  return p;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(HapticCli, PressingIntoAPlaneLogsThePushBack) {
  // Hold 0.1 in front of the plane, then press to 0.2 behind it (the gaze side) and stay;
  // P in the middle of the plane (row 10, column 10: face 420).
  const std::string probe = write("press.txt", "0 0.1 0 -0.1\n0.1 0.1 0 0.2\n0.3 0.1 0 0.2\n");
  const std::string log = tmpfile("press.json");
  std::filesystem::remove(log);
  const CliRun r = run("haptic plane:size=4,res=20x20 --start 420:1,1,1 --probe " + probe +
                       " --stiffness 1200 --damping 0 --max-force 1000 -o " + log);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(log));
  EXPECT_EQ(j["mode"], "static");
  EXPECT_EQ(j["constraint"], "barrier");
  for (const char* k : {"ticks", "elapsed_s", "achieved_hz", "period_jitter_us", "work_p50_us",
                        "work_p99_us", "work_max_us"})
    EXPECT_TRUE(j["stats"].contains(k)) << k;
  const auto& t = j["ticks"];
  ASSERT_EQ(t.size(), 301u) << "0.3 s at 1 kHz, both ends";
  EXPECT_EQ(t[0]["force"][2].get<double>(), 0.0) << "in front of the surface: free";
  EXPECT_FALSE(t[0]["touching"].get<bool>());
  // The simulated hand (spring 400 towards z = 0.2) against the barrier (1200) settles at
  // 400·0.2/1600 = 0.05 behind the surface, pushed back by 1200·0.05 = 60.
  const auto& last = t.back();
  EXPECT_TRUE(last["touching"].get<bool>());
  EXPECT_NEAR(last["probe"][2].get<double>(), 0.05, 2e-3);
  EXPECT_NEAR(last["force"][2].get<double>(), -60, 3);
  EXPECT_NEAR(last["proxy"][2].get<double>(), 0, 1e-12) << "the proxy stays on the surface";
  EXPECT_EQ(last["point"].size(), 3u);
  std::filesystem::remove(log);
  std::filesystem::remove(probe);
}

TEST(HapticCli, CsvByExtensionAndNoOverwriteWithoutForce) {
  const std::string probe = write("still.txt", "0 0 0 0\n0.05 0 0 0\n");
  const std::string log = tmpfile("still.csv");
  std::filesystem::remove(log);
  CliRun r = run("haptic 'torus:res=40x20' --mode dynamic --constraint cage --probe " + probe +
                 " -o " + log);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(log);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,probe_x,probe_y,probe_z,proxy_x,proxy_y,proxy_z,force_x,force_y,force_z,touching,"
            "face,b0,b1,b2,p1,p2,p3,proxy_face");
  EXPECT_EQ(lines(csv), 1 + 51);
  r = run("haptic torus --probe " + probe + " -o " + log);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "spacewalk: error: " + log + ": file exists (use -f/--force to overwrite)\n");
  EXPECT_EQ(slurp(log), csv) << "left as it was";
  r = run("haptic torus --probe " + probe + " -o " + log + " --force");
  EXPECT_EQ(r.code, 0) << r.err;
  std::filesystem::remove(log);
  std::filesystem::remove(probe);
}

TEST(HapticCli, BadInputGetsOneClearLine) {
  const std::string good = write("good.txt", "0 0 0 0\n0.01 0 0 0\n");
  const std::string bad = write("bad.txt", "0 0 0 0\n0.5 0 nan 0\n");
  const std::string log = tmpfile("bad.json");
  std::filesystem::remove(log);
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"plane --probe " + bad + " -o " + log, bad + ":2: 'nan' is not finite"},
      {"plane --probe " + good + " --mode fast -o " + log,
       "haptic mode 'fast': expected static or dynamic"},
      {"plane --probe " + good + " --constraint wall -o " + log,
       "haptic constraint 'wall': expected barrier or cage"},
      {"plane --probe " + good + " --rate 0 -o " + log,
       "haptic rate must be in (0, 20000] Hz (got 0)"},
      {"plane --probe " + good + " --stiffness -5 -o " + log,
       "haptic stiffness must be a positive number (got -5)"},
      {"s3 --constraint cage --probe " + good + " -o " + log,
       "haptic constraint cage: a 3-manifold fills the projection volume, so there is no "
       "surface to hold the probe to; use barrier (its boundary is felt)"},
      {"s3 --angle 30 --probe " + good + " -o " + log,
       "haptic: --direction and --angle set a surface's heading; on a 3-manifold the probe's "
       "offset sets the direction"},
      {"trefoil --probe " + good + " -o " + log,
       "haptic: trefoil is made of 1-simplices; the haptic walker needs a surface (2-simplices) "
       "or a 3-manifold (tetrahedra)"},
      {"plane --probe /nonexistent/probe.txt -o " + log, ""},
  };
  for (const Case& c : cases) {
    const CliRun r = run("haptic " + c.args);
    EXPECT_EQ(r.code, 1) << c.args;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    if (!c.message.empty()) {
      EXPECT_EQ(r.err, "spacewalk: error: " + c.message + "\n");
    }
    EXPECT_FALSE(std::filesystem::exists(log)) << "no log written";
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

// A 3-manifold: the graph of a constant 5×5×5 volume field is the flat cube [0, 1]³ × {0.5}
// in R^4. The probe leaves P straight along view x, out to 2 (beyond every face: the cube's
// diameter is √3): free inside, then held by the boundary with k·(proxy − probe), the proxy
// within the cube.
TEST(HapticCli, ThreeManifoldBoundaryIsFeltAndLogged) {
  std::string values;
  for (int i = 0; i < 125; ++i) values += "0.5 ";
  const std::string field =
      write("cube.nrrd", "NRRD0004\ntype: double\ndimension: 3\nsizes: 5 5 5\nencoding: ascii\n\n" +
                             values + "\n");
  const std::string probe = write("out.txt", "0 0 0 0\n0.2 0 0 0\n0.6 2 0 0\n0.8 2 0 0\n");
  const std::string log = tmpfile("cube.json");
  std::filesystem::remove(log);
  const CliRun r = run("haptic field:" + field +
                       " --start-point 0.45,0.52,0.47,0.5 --stiffness 1200 --damping 0 "
                       "--max-force 1e4 --radius 3 --probe " +
                       probe + " -o " + log);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(log));
  EXPECT_EQ(j["simplex_dimension"], 3);
  EXPECT_EQ(j["dimension"], 4);
  const auto& t = j["ticks"];
  ASSERT_EQ(t.size(), 801u);
  for (const auto& k : {t[0], t.back()}) {
    ASSERT_EQ(k["bary"].size(), 4u);
    double sum = 0;
    for (const auto& b : k["bary"]) sum += b.get<double>();
    EXPECT_NEAR(sum, 1, 1e-12);
    EXPECT_TRUE(k.contains("tet") && k.contains("proxy_tet"));
    EXPECT_EQ(k["point"].size(), 4u);
  }
  EXPECT_FALSE(t[150]["touching"].get<bool>()) << "inside the cube: free";
  EXPECT_EQ(t[150]["force"][0].get<double>(), 0.0);
  const auto& last = t.back();
  ASSERT_TRUE(last["touching"].get<bool>());
  double pen = 0, proxy = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = last["proxy"][i].get<double>() - last["probe"][i].get<double>();
    EXPECT_NEAR(last["force"][i].get<double>(), 1200 * d, 1e-6) << "k·(proxy − probe)";
    pen += d * d;
    proxy += last["proxy"][i].get<double>() * last["proxy"][i].get<double>();
  }
  EXPECT_GT(std::sqrt(pen), 0.05) << "the hand (400 towards 2) is held well outside";
  // The farthest corner from P = (0.45, 0.52, 0.47) is (1, 0, 1) at 0.921.
  EXPECT_LE(std::sqrt(proxy), 0.922) << "the proxy stays in the cube";
  EXPECT_GE(std::sqrt(proxy), 0.45) << "on the boundary: the nearest face is 0.45 away";
  // CSV: the same columns, with the tetrahedron and its 4 barycentrics.
  const std::string csv_log = tmpfile("cube.csv");
  std::filesystem::remove(csv_log);
  ASSERT_EQ(run("haptic field:" + field + " --probe " + probe + " -o " + csv_log).code, 0);
  const std::string csv = slurp(csv_log);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,probe_x,probe_y,probe_z,proxy_x,proxy_y,proxy_z,force_x,force_y,force_z,touching,"
            "tet,b0,b1,b2,b3,p1,p2,p3,p4,proxy_tet");
  for (const std::string& f : {log, csv_log, field, probe}) std::filesystem::remove(f);
}
