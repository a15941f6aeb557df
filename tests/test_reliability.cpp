// Hostile and degenerate inputs: every file of tests/hostile/ (and the real non-manifold
// files of tests/data/ named in tests/hostile/EXPECTATIONS.tsv) is given to the real
// `spacewalk info --json` binary. Each must either be refused with a non-zero exit and a
// `file:line: problem` message containing the expected words, or load (exit 0) with the
// documented policy visible in the JSON (e.g. non-manifold meshes load and are flagged).
// A crash, a sanitizer report, an "internal error" (exit 2), a hang (guarded by timeout(1))
// or an allocation beyond a 4 GiB address-space limit (when not under ASan) fails the case.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sanitizer.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kHostileDir = fs::path(SPACEWALK_TEST_DIR) / "hostile";

/// One line of EXPECTATIONS.tsv: file, exit code, line ("-" = not checked; "NAME:LINE" when
/// the problem is in an included file NAME of tests/hostile), expectation [, extra args].
struct Case {
  std::string file;    ///< name in tests/hostile/, or @data/<path in tests/data>
  int exit = 0;        ///< 0 = loads; 1 = refused
  std::string line;    ///< expected line in the message, "-" when not checked
  std::string expect;  ///< exit 1: words of the message; exit 0: key=value;key=value (JSON)
  std::string args;    ///< optional 5th column: extra `spacewalk info` options (e.g. --weld)
};

std::vector<Case> load_cases() {
  std::vector<Case> cases;
  std::ifstream in(kHostileDir / "EXPECTATIONS.tsv");
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    std::vector<std::string> col;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, '\t');) col.push_back(c);
    if (col.size() != 4 && col.size() != 5) {
      ADD_FAILURE() << "EXPECTATIONS.tsv: bad row (need 4 or 5 tab-separated columns): " << row;
      continue;
    }
    cases.push_back({col[0], std::stoi(col[1]), col[2], col[3], col.size() == 5 ? col[4] : ""});
  }
  return cases;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

struct RunResult {
  int status = -1;  ///< exit code; 128 + signal when killed; 124 on timeout
  std::string out, err;
};

/// Run `spacewalk ARGS` in `cwd` with a timeout (and a memory limit outside ASan, whose
/// shadow memory needs more address space than any limit would allow).
RunResult run_cli(const std::string& args, const fs::path& cwd) {
  static int counter = 0;
  const fs::path tmp = fs::temp_directory_path() /
                       ("sw-rel-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::string cmd = "cd '" + cwd.string() + "' && ";
  if (!kUnderAsan) cmd += "ulimit -v 4194304 && ";
  cmd += std::string("timeout ") + (kUnderAsan ? "300" : "60") + " '" SPACEWALK_BIN "' " + args +
         " >'" + tmp.string() + ".out' 2>'" + tmp.string() + ".err'";
  int raw = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = slurp(tmp.string() + ".out");
  r.err = slurp(tmp.string() + ".err");
  fs::remove(tmp.string() + ".out");
  fs::remove(tmp.string() + ".err");
  return r;
}

fs::path case_path(const Case& c) {
  const std::string data = "@data/";
  if (c.file.rfind(data, 0) == 0)
    return fs::path(SPACEWALK_TEST_DIR) / "data" / c.file.substr(data.size());
  return kHostileDir / c.file;
}

class Hostile : public ::testing::TestWithParam<Case> {};

TEST_P(Hostile, RefusedClearlyOrLoadedWithPolicy) {
  const Case& c = GetParam();
  const fs::path path = case_path(c);
  if (!fs::exists(path)) FAIL() << "missing test file " << path;
  RunResult r = run_cli("info --json " + c.args + " '" + path.string() + "'", kHostileDir);
  SCOPED_TRACE("stderr: " + r.err.substr(0, 2000));
  ASSERT_NE(r.status, 124) << "timed out (hang)";
  ASSERT_LT(r.status, 128) << "killed by a signal";
  ASSERT_EQ(r.err.find("Sanitizer"), std::string::npos) << "sanitizer report";
  ASSERT_NE(r.status, 2) << "internal error (not a typed sw::Error)";
  ASSERT_EQ(r.status, c.exit);
  if (c.exit != 0) {
    // `spacewalk: error: <path>:<line>: <problem>`
    // An error inside an included file names that file: line column "NAME:LINE".
    std::string file = path.string(), line = c.line;
    if (const auto colon = c.line.find(':'); colon != std::string::npos) {
      file = (kHostileDir / c.line.substr(0, colon)).string();
      line = c.line.substr(colon + 1);
    }
    const std::string prefix = "spacewalk: error: " + file + ":";
    EXPECT_NE(r.err.find(prefix), std::string::npos) << "message does not start with " << file;
    if (line != "-")
      EXPECT_NE(r.err.find(prefix + line + ": "), std::string::npos)
          << "message does not name line " << line;
    EXPECT_NE(lower(r.err).find(lower(c.expect)), std::string::npos)
        << "message lacks \"" << c.expect << "\"";
    EXPECT_EQ(r.err.find("out of memory"), std::string::npos)
        << "refused only because an allocation failed: the count must be checked first";
    return;
  }
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out.substr(0, 500);
  std::stringstream ss(c.expect);
  for (std::string kv; std::getline(ss, kv, ';');) {
    if (kv.empty()) continue;
    const auto eq = kv.find('=');
    ASSERT_NE(eq, std::string::npos) << "bad expectation " << kv;
    const std::string key = kv.substr(0, eq);
    ASSERT_TRUE(j.contains(key)) << "JSON lacks key " << key;
    EXPECT_EQ(j[key], nlohmann::json::parse(kv.substr(eq + 1))) << "key " << key;
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.file + info.param.args;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Hostile, ::testing::ValuesIn(load_cases()), case_name);

// Every file of the corpus has an expectation and every expectation a file, so nobody adds a
// hostile input that is never run.
TEST(HostileCorpus, EveryFileHasAnExpectation) {
  std::set<std::string> listed;
  for (const Case& c : load_cases())
    if (c.file.rfind("@data/", 0) != 0) listed.insert(c.file);
  std::set<std::string> present;
  for (const auto& e : fs::directory_iterator(kHostileDir))
    if (e.is_regular_file() && e.path().filename() != "EXPECTATIONS.tsv")
      present.insert(e.path().filename().string());
  for (const auto& f : present) EXPECT_TRUE(listed.count(f)) << f << " has no expectation";
  for (const auto& f : listed) EXPECT_TRUE(present.count(f)) << f << " is listed but missing";
  EXPECT_GE(present.size(), 60u);
}

}  // namespace
