// Robustness: truncated and corrupted versions of real inputs either load or raise
// sw::ParseError — never another exception, a crash or an unbounded allocation (run under
// -DSPACEWALK_SANITIZE=ON to check memory errors too). Also checks the fast number parser
// against std::from_chars on many random decimals.
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/detail/scanner.hpp>
#include <spacewalk/io/io.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Parse and classify: 0 loaded, 1 ParseError; anything else fails the test.
int attempt(const std::string& text, const std::string& name) {
  try {
    sw::io::read_mesh_from_memory(text, name);
    return 0;
  } catch (const sw::ParseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << e.what();
    return 1;
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": unexpected exception type: " << e.what();
    return 2;
  }
}

std::vector<fs::path> inputs() {
  std::vector<fs::path> files;
  const fs::path data = fs::path(SPACEWALK_TEST_DIR) / "data";
  // Not the LIST files (their includes need the folder) nor the README.
  for (auto& e : fs::directory_iterator(data / "io"))
    if (e.path().extension() != ".list" && e.path().extension() != ".md") files.push_back(e.path());
  for (const char* f : {"geomview/xyz.vect", "geomview/tri.4d.vect", "geomview/trapezoid.4d.off",
                        "geomview/hypercube.skel", "cgal/cube-ouvert.off", "geomview/simplex.off"})
    files.push_back(data / f);
  std::sort(files.begin(), files.end());  // one order on every file system: the same trials
  return files;
}

}  // namespace

TEST(IoRobust, EveryTruncationLoadsOrFailsCleanly) {
  int errors = 0;
  for (auto& f : inputs()) {
    const std::string text = slurp(f);
    for (size_t n = 0; n < text.size(); ++n)
      errors += attempt(text.substr(0, n), f.filename().string());
  }
  EXPECT_GT(errors, 100);  // most truncations must be refused
}

TEST(IoRobust, RandomByteCorruptionLoadsOrFailsCleanly) {
  std::mt19937 rng(12345);
  const char alphabet[] = "0123456789-+.eE \n#{}<xnanif";
  for (auto& f : inputs()) {
    const std::string text = slurp(f);
    for (int trial = 0; trial < 300; ++trial) {
      std::string t = text;
      int edits = 1 + int(rng() % 4);
      for (int k = 0; k < edits; ++k) {
        size_t at = rng() % t.size();
        if (rng() % 2)
          t[at] = alphabet[rng() % (sizeof alphabet - 1)];
        else
          t[at] = char(rng() % 256);
      }
      attempt(t, f.filename().string());
    }
  }
}

TEST(IoRobust, HugeCountsAreRefusedBeforeAllocating) {
  // Each would need many GB if trusted; they must fail at once with a header message.
  const char* cases[][2] = {
      {"OFF\n2147483647 2147483647 0\n0 0 0\n", "c.off"},
      {"nOFF 64\n2000000000 1 0\n", "c.off"},
      {"4nMESH 60\n40000 40000\n", "c.off"},
      {"VECT\n2000000000 2000000000 0\n", "c.vect"},
      {"SKEL\n5 2147483647\n", "c.skel"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 2147483647\nproperty double x\n"
       "property double y\nend_header\n",
       "c.ply"},
      {"SPACEWALK-COMPLEX 1\n64 3\n2147483647 2147483647\n", "c.swc"},
      {"MeshVersionFormatted 1\nDimension 3\nVertices\n2147483647\n", "c.mesh"},
  };
  for (auto& c : cases) {
    try {
      sw::io::read_mesh_from_memory(c[0], c[1]);
      ADD_FAILURE() << c[0];
    } catch (const sw::ParseError& e) {
      std::string m = e.what();
      EXPECT_TRUE(m.find("header announces") != std::string::npos ||
                  m.find("exceeds 2^31-1") != std::string::npos)
          << m;
    }
  }
}

TEST(IoScanner, FastNumbersMatchFromChars) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200000; ++i) {
    std::string s;
    if (rng() % 2) s += '-';
    int int_digits = int(rng() % 12), frac_digits = int(rng() % 24);
    for (int k = 0; k < int_digits; ++k) s += char('0' + rng() % 10);
    if (frac_digits || int_digits == 0) {
      s += '.';
      for (int k = 0; k < std::max(frac_digits, int_digits == 0 ? 1 : 0); ++k)
        s += char('0' + rng() % 10);
    }
    if (rng() % 8 == 0) {
      s += 'e';
      s += std::to_string(int(rng() % 40) - 20);
    }
    double want;
    auto r = std::from_chars(s.data(), s.data() + s.size(), want);
    ASSERT_EQ(r.ec, std::errc()) << s;
    const std::string text = s + " ";  // the scanner keeps a view: the text must outlive it
    sw::io::detail::Scanner sc(text, "n");
    double got = sc.number("x");
    ASSERT_EQ(got, want) << s;
    ASSERT_EQ(std::signbit(got), std::signbit(want)) << s;
  }
  for (const char* s : {"123456789012345678", "-42", "0", "+17", "000123"}) {
    sw::io::detail::Scanner sc(s, "n");
    long long want;
    sw::io::detail::parse_int(s, want);
    EXPECT_EQ(sc.integer("i"), want) << s;
  }
  sw::io::detail::Scanner big("12345678901234567890123", "n");
  EXPECT_THROW(big.integer("i"), sw::ParseError);  // does not fit
}
