// Output safety: no command overwrites an existing file without --force, a write
// goes to a temporary file in the same folder that is renamed on success (so the target is
// replaced atomically: a new inode, never a truncated old one), a refused or failed write
// leaves neither the target nor a temporary behind, and a run killed in the middle of a
// write never leaves a half-written file under the target's name.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <spacewalk/io/io.hpp>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct CliRun {
  int status;
  std::string err;
};

CliRun spacewalk(const std::string& args, const fs::path& cwd) {
  const std::string errf = (cwd / "stderr.txt").string();
  const std::string cmd =
      "cd '" + cwd.string() + "' && '" SPACEWALK_BIN "' " + args + " >/dev/null 2>'" + errf + "'";
  const int raw = std::system(cmd.c_str());
  CliRun r{WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw), slurp(errf)};
  fs::remove(errf);
  return r;
}

ino_t inode(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_ino;
}

/// Files in dir other than the expected ones (leftover temporaries).
std::vector<std::string> extra_files(const fs::path& dir, const std::set<std::string>& expected) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (!expected.count(n) && n != "stderr.txt") out.push_back(n);
  }
  return out;
}

class OutputSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::temp_directory_path() / "sw-output-XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    dir = templ;
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(OutputSafety, ConvertRefusesToOverwriteWithoutForce) {
  ASSERT_EQ(spacewalk("convert torus:res=8x4 out.off -q", dir).status, 0);
  const std::string before = slurp(dir / "out.off");
  const ino_t ino = inode(dir / "out.off");
  CliRun r = spacewalk("convert sphere:res=8x4 out.off -q", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("exists"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "out.off"), before);
  EXPECT_EQ(inode(dir / "out.off"), ino);
  EXPECT_TRUE(extra_files(dir, {"out.off"}).empty());
}

TEST_F(OutputSafety, ForceReplacesAtomicallyByRename) {
  ASSERT_EQ(spacewalk("convert torus:res=8x4 out.ply -q", dir).status, 0);
  const std::string before = slurp(dir / "out.ply");
  const ino_t ino = inode(dir / "out.ply");
  ASSERT_EQ(spacewalk("convert sphere:res=8x4 out.ply -q --force", dir).status, 0);
  EXPECT_NE(slurp(dir / "out.ply"), before);
  // A new inode: the old file was replaced by a rename, not truncated and rewritten in place.
  EXPECT_NE(inode(dir / "out.ply"), ino);
  EXPECT_TRUE(extra_files(dir, {"out.ply"}).empty());
  auto m = sw::io::read_mesh((dir / "out.ply").string());
  EXPECT_GT(m.num_simplices(), 0);
}

TEST_F(OutputSafety, RefusedWriteLeavesNothing) {
  // OFF cannot hold 3-simplices; a missing folder cannot hold anything.
  CliRun r = spacewalk("convert s3 out.off", dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.off"));
  r = spacewalk("convert torus no-such-folder/out.off", dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "no-such-folder"));
  r = spacewalk("convert torus out.unknown-extension", dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(extra_files(dir, {}).empty());
}

TEST_F(OutputSafety, ExistingDirectoryIsNeverReplaced) {
  fs::create_directory(dir / "taken.off");
  CliRun r = spacewalk("convert torus taken.off --force", dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(fs::is_directory(dir / "taken.off"));
}

// Kill the writer at an arbitrary moment: the target name then holds either nothing or the
// complete file, never a prefix. (Whichever moment the signal lands, the assertion holds.)
TEST_F(OutputSafety, KilledWriteNeverLeavesAHalfFile) {
  for (const char* delay : {"0.2", "0.5", "1.0"}) {
    SCOPED_TRACE(delay);
    fs::remove(dir / "big.swc");
    const std::string cmd = "cd '" + dir.string() + "' && timeout -s KILL " + delay + " '" +
                            SPACEWALK_BIN "' convert torus:res=400x200 big.swc -q 2>/dev/null";
    (void)std::system(cmd.c_str());
    if (!fs::exists(dir / "big.swc")) continue;  // killed before the rename: fine
    sw::MeshData m;
    ASSERT_NO_THROW(m = sw::io::read_mesh((dir / "big.swc").string()));
    EXPECT_EQ(m.num_simplices(), 2 * 400 * 200);
  }
}

TEST_F(OutputSafety, TraceOutputRefusesToOverwriteWithoutForce) {
  const std::string args = "trace torus --start 0:0.3,0.3,0.4 --angle 30 -o path.json";
  CliRun first = spacewalk(args + " --length 3", dir);
  if (first.status != 0 && first.err.find("trace") != std::string::npos &&
      first.err.find("not") != std::string::npos && !fs::exists(dir / "path.json"))
    GTEST_SKIP() << "`spacewalk trace` not available in this build: " << first.err;
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string before = slurp(dir / "path.json");
  const ino_t ino = inode(dir / "path.json");
  CliRun again = spacewalk(args + " --length 4", dir);
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("exists"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(dir / "path.json"), before);
  CliRun forced = spacewalk(args + " --length 4 --force", dir);
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_NE(slurp(dir / "path.json"), before);
  EXPECT_NE(inode(dir / "path.json"), ino);
  EXPECT_TRUE(extra_files(dir, {"path.json"}).empty());
}

}  // namespace
