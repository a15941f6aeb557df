// Replays the fuzzers' inputs through the fuzz oracle (fuzz/fuzz_oracle.hpp) in the ordinary
// build, so CI checks every committed seed, every past finding (fuzz/regressions/<target>/),
// the hostile corpus and the files of tests/data even where clang/libFuzzer is not
// used: readers refuse only with ParseError, what they accept is consistent, builds validate,
// topology is self-consistent and the .swc writer round-trips exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../fuzz/build_decoder.hpp"
#include "../fuzz/fuzz_oracle.hpp"
#include "../fuzz/include_fixture.hpp"
#include "../fuzz/trace_oracle.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kFuzzDir = fs::path(SPACEWALK_TEST_DIR) / ".." / "fuzz";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// File name a target's reader sees (mirrors fuzz/fuzz_<target>.cpp).
std::string reader_name(const std::string& target) {
  if (target == "off") return "fuzz.off";
  if (target == "gv_mesh" || target == "medit") return "fuzz.mesh";
  if (target == "skel") return "fuzz.skel";
  if (target == "vect") return "fuzz.vect";
  if (target == "list") return sw::fuzz::include_fixture_dir() + "/fuzz.list";
  if (target == "obj") return "fuzz.obj";
  if (target == "ply") return "fuzz.ply";
  if (target == "swc") return "fuzz.swc";
  if (target == "vtk_mesh") return "fuzz.vtk";
  if (target == "vtu") return "fuzz.vtu";
  if (target == "msh") return "fuzz.msh";
  return "";
}

const std::vector<std::string> kTargets = {
    "off",   "gv_mesh", "skel", "vect", "list", "obj",      "ply", "medit", "swc",
    "build", "trace",   "pgm",  "nrrd", "vtk",  "vtk_mesh", "vtu", "msh",   "tetgen"};

/// One input through the target's oracle; an OracleFailure becomes a test failure.
void replay(const std::string& target, const fs::path& file) {
  SCOPED_TRACE(target + ": " + file.string());
  const std::string bytes = slurp(file);
  try {
    if (target == "pgm" || target == "nrrd" || target == "vtk") {
      sw::fuzz::check_field_input(bytes, "fuzz." + target);
      return;
    }
    if (target == "trace") {
      sw::fuzz::check_trace_input(bytes);
      return;
    }
    if (target == "tetgen") {
      sw::fuzz::check_tetgen_input(bytes);
      return;
    }
    if (target == "build") {
      auto m = sw::fuzz::decode_mesh(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      sw::SimplicialComplex c;
      if (sw::fuzz::check_build(m, "fuzz_build", &c))
        sw::fuzz::check_swc_round_trip(c, "fuzz_build");
      return;
    }
    sw::fuzz::check_reader_input(bytes, reader_name(target));
    sw::io::ReadOptions homogeneous;
    homogeneous.homogeneous_4off = true;
    sw::fuzz::check_reader_input(bytes, reader_name(target), homogeneous);
  } catch (const sw::fuzz::OracleFailure& e) {
    ADD_FAILURE() << "oracle: " << e.what();
  }
}

TEST(FuzzReplay, CommittedSeeds) {
  size_t n = 0;
  for (const auto& t : kTargets)
    for (const auto& f : files_in(kFuzzDir / "seeds" / t)) {
      replay(t, f);
      ++n;
    }
  EXPECT_GT(n, 40u);
}

TEST(FuzzReplay, Regressions) {
  size_t n = 0;
  for (const auto& t : kTargets)
    for (const auto& f : files_in(kFuzzDir / "regressions" / t)) {
      replay(t, f);
      ++n;
    }
  if (n == 0) GTEST_SKIP() << "no regression inputs committed yet";
}

// The hostile corpus and the test data, read under their real names (so includes resolve
// and the content decides the format).
void replay_as_file(const fs::path& f) {
  SCOPED_TRACE(f.string());
  try {
    sw::fuzz::check_reader_input(slurp(f), f.string());
  } catch (const sw::fuzz::OracleFailure& e) {
    ADD_FAILURE() << "oracle: " << e.what();
  }
}

TEST(FuzzReplay, HostileCorpus) {
  auto files = files_in(fs::path(SPACEWALK_TEST_DIR) / "hostile");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files)
    if (f.filename() != "EXPECTATIONS.tsv") replay_as_file(f);
}

// The real and hand-made files of tests/data (sources in each folder's README).
TEST(FuzzReplay, TestData) {
  size_t n = 0;
  for (const auto& f : files_in(fs::path(SPACEWALK_TEST_DIR) / "data")) {
    if (f.extension() == ".md" || f.filename() == "COPYING") continue;
    if (f.parent_path().filename() == "fields") {
      SCOPED_TRACE(f.string());
      try {
        sw::fuzz::check_field_input(slurp(f), f.string());
      } catch (const sw::fuzz::OracleFailure& e) {
        ADD_FAILURE() << "oracle: " << e.what();
      }
    } else {
      replay_as_file(f);
    }
    ++n;
  }
  EXPECT_GT(n, 25u);
}

}  // namespace
