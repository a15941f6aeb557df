#pragma once
/// \file include_fixture.hpp
/// A small folder of files that Geomview `{ < file }` includes can reach, for the LIST
/// fuzz target and its replay test: good children of each kind, a self-include, a two-file
/// loop, a chain deeper than kMaxIncludeDepth, and a sub-folder (relative resolution).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace sw::fuzz {

/// Create the folder once per process (under $TMPDIR or /tmp) and return its path; a LIST
/// input is read as "<folder>/fuzz.list" so relative includes resolve inside it.
inline const std::string& include_fixture_dir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/spacewalk-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    namespace fs = std::filesystem;
    auto put = [&](const std::string& rel, const std::string& text) {
      fs::path p = fs::path(templ) / rel;
      fs::create_directories(p.parent_path());
      std::ofstream(p) << text;
    };
    put("tri.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    put("quad4.off", "4OFF\n4 1 0\n0 0 0 0\n1 0 0 0\n1 1 0 1\n0 1 0 1\n4 0 1 2 3\n");
    put("grid.mesh", "MESH\n2 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
    put("edge.skel", "SKEL\n2 1\n0 0 0\n1 0 0\n2 0 1\n");
    put("curve.vect", "VECT\n1 3 0\n3\n0\n0 0 0\n1 0 0\n1 1 0\n");
    put("self.list", "LIST { < self.list }\n");
    put("a.list", "LIST { < b.list } { < tri.off }\n");
    put("b.list", "LIST { < a.list }\n");
    for (int i = 0; i < 20; ++i)  // deeper than any sane include limit
      put("chain" + std::to_string(i) + ".list", "{ < chain" + std::to_string(i + 1) + ".list }\n");
    put("chain20.list", "{ < tri.off }\n");
    put("sub/up.list", "LIST { < ../tri.off } { < ../sub/inner.off }\n");
    put("sub/inner.off", "OFF\n3 1 0\n0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n");
    return templ;
  }();
  return dir;
}

}  // namespace sw::fuzz
