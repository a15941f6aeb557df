// One command-line convention, tried as a new user would: --weld [TOL] on every command that
// reads a mesh (Geomview's 6-digit seams weld into RP^2 and the torus), -f = --force, the
// output format from the extension, inapplicable flags refused, a crossing guard, an
// out-of-plane direction refused, "did you mean", and info naming the surface.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sanitizer.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

/// Run a shell command line; stdout and stderr apart.
Result run_shell(const std::string& line) {
  char t[] = "/tmp/sw_conv_err_XXXXXX";
  const int fd = mkstemp(t);
  if (fd >= 0) close(fd);
  const std::string cmd = "(" + line + ") 2>" + t;
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(t);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  fs::remove(t);
  return r;
}

Result run(const std::string& args) {
  return run_shell(std::string(SPACEWALK_BIN) + " " + args);
}

/// The command under `ulimit -v kib` (address space in KiB); unlimited under ASan.
Result run_limited(long kib, const std::string& args) {
  if (kUnderAsan) return run(args);
  return run_shell("sh -c 'ulimit -v " + std::to_string(kib) + "; exec " +
                   std::string(SPACEWALK_BIN) + " " + args + "'");
}

const std::string kGeom = std::string(SPACEWALK_TEST_DIR) + "/data/geomview/";

class Conventions : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(SPACEWALK_BIN)) GTEST_SKIP() << "spacewalk executable not built";
    char t[] = "/tmp/sw_conv_XXXXXX";
    dir_ = mkdtemp(t);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string path(const std::string& f) const { return dir_ + "/" + f; }
  std::string dir_;
};

nlohmann::json info_json(const std::string& args) {
  const Result r = run("info --json " + args);
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

}  // namespace

// 6-digit Geomview files: χ and orientability only come out right once the seams weld.
TEST_F(Conventions, DefaultWeldMakesTheCrosscapRP2AndTheFlatTorusATorus) {
  const auto raw = info_json(kGeom + "crosscap");
  EXPECT_GT(raw["boundary_facets"].get<long>(), 0);  // unwelded: a disk
  EXPECT_GT(raw["near_coincident_vertices"].get<long>(), 0);
  const Result text = run("info " + kGeom + "crosscap");
  EXPECT_NE(text.out.find("--weld"), std::string::npos) << text.out;

  const auto cc = info_json("--weld " + kGeom + "crosscap");  // --weld before MESH
  EXPECT_EQ(cc["euler_characteristic"], 1);
  EXPECT_EQ(cc["orientable"], false);
  EXPECT_EQ(cc["boundary_facets"], 0);
  EXPECT_EQ(cc["surface_type"], "RP^2 (projective plane)");

  const auto ft = info_json(kGeom + "flattorus --weld 1e-4");
  EXPECT_EQ(ft["euler_characteristic"], 0);
  EXPECT_EQ(ft["orientable"], true);
  EXPECT_EQ(ft["boundary_facets"], 0);
  EXPECT_EQ(ft["surface_type"], "torus");
  EXPECT_EQ(info_json(kGeom + "flattorus --weld")["surface_type"], "torus");
}

// A fine mesh keeps every vertex: the default distance is far below its shortest edge.
TEST_F(Conventions, DefaultWeldKeepsTheVerticesOfAFineMesh) {
  const auto fine = info_json("'torus:res=600x300' --weld");
  EXPECT_EQ(fine["welded_vertices"], 0);
  EXPECT_EQ(fine["vertices"], 600 * 300);
  EXPECT_EQ(fine["euler_characteristic"], 0);
}

TEST_F(Conventions, TheWeldedCrosscapIsWalkedAsRP2) {
  const std::string walk =
      "trace " + kGeom + "crosscap --start 100:1,1,1 --angle 30 --length 30 --format json";
  const Result raw = run(walk);
  ASSERT_EQ(raw.status, 0) << raw.err;
  EXPECT_EQ(nlohmann::json::parse(raw.out)["stopped"], "boundary");  // the seam, unwelded
  const Result welded = run(walk + " --weld");
  ASSERT_EQ(welded.status, 0) << welded.err;
  const auto j = nlohmann::json::parse(welded.out);
  EXPECT_EQ(j["stopped"], "length");
  EXPECT_NEAR(j["length"].get<double>(), 30.0, 1e-9);
}

TEST_F(Conventions, WeldIsOneSpellingOnEveryCommandThatReadsAMesh) {
  const Result c = run("convert " + kGeom + "crosscap " + path("cc.off") + " --weld");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(info_json(path("cc.off"))["surface_type"], "RP^2 (projective plane)");
  const Result f = run("family " + kGeom + "crosscap --weld --start 100:1,1,1 --angle 0 --fan 3 " +
                       "--length 1 -o " + path("f.csv"));
  EXPECT_EQ(f.status, 0) << f.err;
  for (const char* cmd : {"view", "render", "walk"}) {
    const Result h = run(std::string(cmd) + " --help");
    if (h.status != 0) continue;  // a build without the GUI has no such command
    EXPECT_NE(h.out.find("--weld"), std::string::npos) << cmd;
  }
  const Result bad = run("info torus --weld=-1");
  EXPECT_NE(bad.status, 0);
}

TEST_F(Conventions, ShortFIsForceEverywhere) {
  const std::string off = path("t.off");
  ASSERT_EQ(run("convert torus " + off).status, 0);
  const Result again = run("convert torus " + off);
  EXPECT_NE(again.status, 0);
  EXPECT_NE(again.err.find("file exists"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("-f/--force"), std::string::npos) << again.err;
  EXPECT_EQ(run("convert torus " + off + " -f").status, 0);
  const std::string js = path("t.json");
  ASSERT_EQ(run("trace torus --start 0:1,1,1 --angle 10 --length 1 -o " + js).status, 0);
  EXPECT_NE(run("trace torus --start 0:1,1,1 --angle 10 --length 1 -o " + js).status, 0);
  EXPECT_EQ(run("trace torus --start 0:1,1,1 --angle 10 --length 1 -f -o " + js).status, 0);
  for (const char* cmd : {"convert", "trace", "family", "view", "render", "walk", "figure"}) {
    const Result h = run(std::string(cmd) + " --help");
    const bool gui = std::string(cmd) == "view" || std::string(cmd) == "render" ||
                     std::string(cmd) == "walk" || std::string(cmd) == "figure";
    if (gui && h.status != 0) continue;  // a build without the GUI has no such command
    EXPECT_NE(h.out.find("-f,--force"), std::string::npos) << cmd << ":\n" << h.out;
  }
}

TEST_F(Conventions, OutputFormatFollowsTheExtension) {
  const std::string csv = path("f.csv");
  const Result r = run("family torus --start 0:1,1,1 --angle 0 --fan 4 --length 1 -o " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("path,index,face,x1", 0), 0u) << header;
  const Result mismatch =
      run("trace torus --start 0:1,1,1 --angle 0 --length 1 --format json -o " + path("g.csv"));
  EXPECT_NE(mismatch.status, 0);
  EXPECT_NE(mismatch.err.find("does not match"), std::string::npos) << mismatch.err;
  EXPECT_FALSE(fs::exists(path("g.csv")));
  const Result unknown =
      run("trace torus --start 0:1,1,1 --angle 0 --length 1 -o " + path("g.txt"));
  EXPECT_NE(unknown.status, 0);
  EXPECT_NE(unknown.err.find(".txt"), std::string::npos) << unknown.err;
  const Result conv = run("convert torus " + path("t.ply") + " --format off");
  EXPECT_NE(conv.status, 0);
  EXPECT_NE(conv.err.find("does not match"), std::string::npos) << conv.err;
}

TEST_F(Conventions, AFamilyOverTheCrossingLimitLeavesNoCsv) {
  // The csv is written while the family is traced; a member over the limit still fails the
  // command before the file exists.
  const std::string csv = path("over.csv");
  const Result r = run(
      "family torus --start 0:1,1,1 --angle 0 --fan 600 --length 2 --max-crossings 40 -o " + csv);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--max-crossings 40"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(csv));
  const Result ok = run("family torus --start 0:1,1,1 --angle 0 --fan 600 --length 2 -o " + csv);
  ASSERT_EQ(ok.status, 0) << ok.err;
  std::ifstream in(csv);
  long long rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_GT(rows, 600 * 3);  // header, then every member's points
}

TEST_F(Conventions, OptionsThatDoNotApplyAreRefused) {
  const std::string s3 = "trace s3 --start 0:0.25,0.25,0.25,0.25 --direction 1,0,0,0 --length 1";
  EXPECT_EQ(run(s3).status, 0);
  const Result reflect = run(s3 + " --boundary reflect");
  EXPECT_NE(reflect.status, 0);
  EXPECT_NE(reflect.err.find("--boundary reflect"), std::string::npos) << reflect.err;
  const std::string torus = "trace torus --start 0:1,1,1 --angle 10 --length 1";
  const Result frames = run(torus + " --format csv --frames");
  EXPECT_NE(frames.status, 0);
  EXPECT_NE(frames.err.find("--frames"), std::string::npos) << frames.err;
  const Result frenet = run(torus + " --frenet");
  EXPECT_NE(frenet.status, 0);
  EXPECT_NE(frenet.err.find("curve"), std::string::npos) << frenet.err;
  const Result help = run("family --help");
  EXPECT_EQ(help.out.find("--curve-mode"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("--frenet"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--fan"), std::string::npos) << help.out;
}

TEST_F(Conventions, MaxCrossingsStopsAnEndlessWalkWithAnEstimate) {
  const Result r = run("trace torus --start 0:1,1,1 --angle 10 --length 1e12 -o " + path("x.csv"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--max-crossings"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("x.csv")));
  // Within a raised guard the same walk runs; 100 crossings of the torus are not enough for 10.
  EXPECT_NE(run("trace torus --start 0:1,1,1 --angle 10 --length 10 --max-crossings 100").status,
            0);
  EXPECT_EQ(run("trace torus --start 0:1,1,1 --angle 10 --length 10 --max-crossings 100000 "
                "--format csv")
                .status,
            0);
}

TEST_F(Conventions, AFanOfAMillionIsRefusedAsAWholeWithoutMemory) {
  // Each member is far within the budget; the family is not. Refused before any walking, so
  // it needs no memory: 512 MiB of address space is far less than the million members' paths
  // (and than what the walk would allocate before the budget stopped it).
  const std::string csv = path("million.csv");
  const Result r = run_limited(
      524288, "family torus --start 0:1,1,1 --angle 0 --fan 1000000 --length 100 -o " + csv);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("spacewalk: error: over the crossing budget: this family of 1000000 "
                       "paths of length 100 would make about"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("more than --max-crossings 1000000 (raise it, or walk less)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(csv));
}

TEST_F(Conventions, FamiliesWalkThreeManifolds) {
  const Result fan =
      run("family s3 --start 0:1,1,1,1 --direction 1,0.5,0.2,0.1 --fan 6 --length 0.5");
  ASSERT_EQ(fan.status, 0) << fan.err;
  const auto j = nlohmann::json::parse(fan.out);
  ASSERT_EQ(j["paths"].size(), 6u);
  EXPECT_EQ(j["mesh"]["source"], "s3");
  EXPECT_EQ(j["paths"][0]["simplex_dimension"], 3);
  const Result curve = run("family torus-knot --start 0:0.5 --fan 3 --length 1");
  EXPECT_EQ(curve.status, 1);
  EXPECT_NE(curve.err.find("a curve has one geodesic through a point"), std::string::npos)
      << curve.err;
}

TEST_F(Conventions, ADirectoryHidesNoShapeAndIsOneLine) {
  fs::create_directories(path("torus"));
  const Result folder = run("info " + dir_);
  EXPECT_EQ(folder.status, 1);
  EXPECT_EQ(folder.err, "spacewalk: error: " + dir_ + ": is a directory, not a mesh file\n");
  const std::string inside = "cd " + dir_ + " && " + std::string(SPACEWALK_BIN) + " info torus";
  EXPECT_EQ(std::system((inside + " >/dev/null 2>&1").c_str()), 0)
      << "a folder named torus beside the command hides nothing";
}

TEST_F(Conventions, ADirectionOutOfTheFacePlaneIsWarnedOrRefusedWithItsAngle) {
  // Face 0 of the default torus is nearly vertical at the outer equator: its normal is ~x.
  const Result r = run("trace torus --start 0:1,1,1 --direction 1,0,0 --length 1");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("° out of the plane"), std::string::npos) << r.err;
  const Result ok = run("trace torus --start 0:1,1,1 --direction 0,0,1 --length 1");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
  // In the smooth tangent plane of the Clifford torus, a few degrees off a coarse facet:
  // walked, with the angle said.
  const Result lean =
      run("trace 'clifford-torus:res=24x24' --start-point 0.7071,0,0.7071,0 --direction 0,1,0,0.5 "
          "--length 1");
  EXPECT_EQ(lean.status, 0) << lean.err;
  EXPECT_NE(lean.err.find("° out of the plane"), std::string::npos) << lean.err;
}

TEST_F(Conventions, NearMissNamesGetDidYouMean) {
  for (const char* spec : {"toros", "Torus"}) {
    const Result r = run(std::string("info ") + spec);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("did you mean 'torus'"), std::string::npos) << r.err;
  }
  const Result cmd = run("inof torus");
  EXPECT_NE(cmd.status, 0);
  EXPECT_NE(cmd.err.find("did you mean 'info'"), std::string::npos) << cmd.err;
}

TEST_F(Conventions, InfoNamesTheSurface) {
  EXPECT_EQ(info_json("sphere")["surface_type"], "sphere");
  EXPECT_EQ(info_json("torus")["surface_type"], "torus");
  EXPECT_EQ(info_json("klein-bottle")["surface_type"], "Klein bottle");
  EXPECT_EQ(info_json("plane")["surface_type"], "disk");
  EXPECT_EQ(info_json("cylinder")["surface_type"], "annulus");
  EXPECT_EQ(info_json("mobius")["surface_type"], "Möbius strip");
  EXPECT_EQ(info_json("projective-plane")["surface_type"], "RP^2 (projective plane)");
  const Result text = run("info plane");
  EXPECT_NE(text.out.find("in 1 component\n"), std::string::npos) << text.out;  // singular
  EXPECT_EQ(text.out.find("1 components"), std::string::npos) << text.out;
}
