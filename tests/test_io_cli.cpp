// `spacewalk convert`: converts between formats, refuses to overwrite without --force, and
// reports bad input as "file:line: problem" with a non-zero exit status.
#include <spacewalk/io/io.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  std::string cmd = std::string(SPACEWALK_BIN) + " " + args + " 2>&1";
  Result r{-1, {}};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(SPACEWALK_BIN)) GTEST_SKIP() << "spacewalk executable not built";
    char t[] = "/tmp/sw_io_cli_XXXXXX";
    dir_ = mkdtemp(t);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string path(const std::string& f) const { return dir_ + "/" + f; }
  std::string dir_;
};

const std::string kData = std::string(SPACEWALK_TEST_DIR) + "/data/io/";

}  // namespace

TEST_F(CliTest, ConvertsAndRefusesToOverwrite) {
  const std::string out = path("sq.swc");
  Result r = run("convert " + kData + "square.off " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  sw::MeshData m = sw::io::read_mesh(out);
  EXPECT_EQ(m.num_vertices(), 4);
  EXPECT_EQ(m.num_simplices(), 2);
  Result again = run("convert " + kData + "square.off " + out);
  EXPECT_NE(again.status, 0);
  EXPECT_NE(again.output.find("exists"), std::string::npos) << again.output;
  Result forced = run("convert --force " + kData + "tet.mesh " + out);
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_EQ(sw::io::read_mesh(out).K, 3);
}

TEST_F(CliTest, FormatOptionAndHomogeneous) {
  const std::string out = path("t.dat");
  Result r = run("convert --format ply-ascii --homogeneous " + std::string(SPACEWALK_TEST_DIR) +
                 "/data/geomview/trapezoid.4d.off " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  sw::MeshData m = sw::io::read_mesh(out);
  EXPECT_EQ(m.N, 3);
  EXPECT_EQ(m.num_simplices(), 12);
}

TEST_F(CliTest, BadInputReportsFileAndLine) {
  const std::string bad = path("bad.off");
  std::ofstream(bad) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n";
  Result r = run("convert " + bad + " " + path("o.off"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find(bad + ":6: vertex index 9 out of range"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("o.off")));
  Result k3 = run("convert " + kData + "tet.mesh " + path("o.off"));
  EXPECT_NE(k3.status, 0);
  EXPECT_NE(k3.output.find("OFF holds surfaces"), std::string::npos) << k3.output;
}
