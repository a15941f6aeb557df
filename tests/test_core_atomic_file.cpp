// The one atomic file writer: no clobbering without force, symlinks replaced rather than
// written through, and no temporary left behind whatever fails.
#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/error.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char t[] = "/tmp/sw_atomic_XXXXXX";
    dir_ = mkdtemp(t);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  /// Every entry of the folder (a leftover temporary would show here).
  int entries() const { return int(std::distance(fs::directory_iterator(dir_), {})); }
  fs::path dir_;
};

}  // namespace

TEST_F(AtomicFile, WritesPiecesAndRefusesToOverwriteWithoutForce) {
  const fs::path p = dir_ / "a.txt";
  sw::write_file_atomic(p, false, [](const sw::ByteSink& put) {
    put("one ");
    put("two");
  });
  EXPECT_EQ(slurp(p), "one two");
  EXPECT_THROW(sw::write_file_atomic(p, false, std::string_view("three")), sw::FileExistsError);
  EXPECT_EQ(slurp(p), "one two");
  sw::write_file_atomic(p, true, std::string_view("three"));
  EXPECT_EQ(slurp(p), "three");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFile, ReplacesASymlinkInsteadOfWritingThroughIt) {
  const fs::path target = dir_ / "users-file.txt", link = dir_ / "link.txt";
  { std::ofstream(target) << "precious"; }
  fs::create_symlink(target, link);
  EXPECT_THROW(sw::write_file_atomic(link, false, std::string_view("x")), sw::FileExistsError);
  sw::write_file_atomic(link, true, std::string_view("new"));
  EXPECT_EQ(slurp(target), "precious");
  EXPECT_FALSE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(slurp(link), "new");
  // A dangling symlink is a file that exists, too.
  const fs::path dangling = dir_ / "dangling";
  fs::create_symlink(dir_ / "nowhere", dangling);
  EXPECT_THROW(sw::write_file_atomic(dangling, false, std::string_view("x")), sw::FileExistsError);
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
}

TEST_F(AtomicFile, RemovesItsTemporaryWhenTheProducerThrows) {
  const fs::path p = dir_ / "b.txt";
  { std::ofstream(p) << "old"; }
  EXPECT_THROW(sw::write_file_atomic(p, true,
                                     [](const sw::ByteSink& put) {
                                       put("half");
                                       throw sw::ArgumentError("producer failed");
                                     }),
               sw::ArgumentError);
  EXPECT_EQ(slurp(p), "old");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFile, NamesAMissingFolderAndAFolderInTheWay) {
  try {
    sw::write_file_atomic(dir_ / "no-such" / "c.txt", false, std::string_view("x"));
    FAIL() << "no error";
  } catch (const sw::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  fs::create_directory(dir_ / "sub");
  try {
    sw::write_file_atomic(dir_ / "sub", true, std::string_view("x"));
    FAIL() << "no error";
  } catch (const sw::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(dir_ / "sub"));
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFile, RewritesWhatItHasWrittenAndNothingPastIt) {
  const fs::path p = dir_ / "r.bin";
  sw::write_file_atomic_rewritable(p, false,
                                   [](const sw::ByteSink& put, const sw::ByteRewrite& rewrite) {
                                     put("hello ");
                                     put("world");
                                     rewrite(0, "J");
                                     rewrite(6, "W");
                                     rewrite(11, "");
                                   });
  EXPECT_EQ(slurp(p), "Jello World");
  // A rewrite past the end fails the write: no file, no temporary.
  EXPECT_THROW(
      sw::write_file_atomic_rewritable(dir_ / "s.bin", false,
                                       [](const sw::ByteSink& put, const sw::ByteRewrite& rewrite) {
                                         put("abc");
                                         rewrite(2, "xy");
                                       }),
      sw::IoError);
  EXPECT_FALSE(fs::exists(dir_ / "s.bin"));
  EXPECT_EQ(entries(), 1);
}
