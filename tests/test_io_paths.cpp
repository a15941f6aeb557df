// io/paths: the text formats of paths (csv, obj, vect) written through the streaming
// sink. The oracle is the data itself: every number read back is the double written
// (shortest round-trip text), row and index structure as documented in docs/walk.md, and a
// large output handed on in bounded pieces that join to exactly the one-string text, and a
// family streamed batch by batch that is the kept family's text byte for byte.
#include "walk_meshes.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/output.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/walk/trace.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

using namespace sw;
using namespace sw::io;
using sw::walk::FamilyOptions;
using sw::walk::FamilyResult;
using sw::walk::SurfacePoint;
using sw::walk::trace_family;
using sw::walk::trace_family_each;
using sw::walk::TraceResult;
using sw::walk::WalkMesh;

namespace {

struct Paths {
  std::vector<PointArray> points;
  std::vector<std::vector<Index>> faces;
  std::vector<PathView> views;
};

/// `count` paths of random doubles (all magnitudes and signs) in R^n, `len` points each.
Paths random_paths(int n, int count, size_t len, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mant(-1, 1);
  std::uniform_int_distribution<int> expo(-30, 30);
  Paths p;
  p.points.reserve(size_t(count));
  p.faces.reserve(size_t(count));
  for (int c = 0; c < count; ++c) {
    p.points.emplace_back(n);
    p.faces.emplace_back();
    for (size_t i = 0; i < len; ++i) {
      double* x = p.points.back().grow(1);
      for (int k = 0; k < n; ++k) x[k] = std::ldexp(mant(rng), expo(rng));
      if (i + 1 < len) p.faces.back().push_back(Index(rng() % 1000000));
    }
  }
  for (int c = 0; c < count; ++c)
    p.views.push_back({n, &p.points[size_t(c)], &p.faces[size_t(c)], Index(7 + c)});
  return p;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> f;
  std::stringstream ls(line);
  for (std::string c; std::getline(ls, c, sep);) f.push_back(c);
  return f;
}

}  // namespace

TEST(IoPaths, CsvReadsBackEveryDoubleExactly) {
  for (int n : {2, 3, 6}) {
    const Paths p = random_paths(n, 3, 20000, 11 + unsigned(n));  // > 1 MiB: several pieces
    const std::string text = paths_to_text("csv", p.views);
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    std::string header = "path,index,face";
    for (int k = 1; k <= n; ++k) header += ",x" + std::to_string(k);
    EXPECT_EQ(line, header);
    size_t rows = 0;
    for (int c = 0; c < 3; ++c)
      for (size_t i = 0; i < 20000; ++i, ++rows) {
        ASSERT_TRUE(std::getline(in, line)) << "row " << rows;
        const auto f = split(line, ',');
        ASSERT_EQ(f.size(), size_t(3 + n)) << line;
        EXPECT_EQ(std::stoi(f[0]), c);
        EXPECT_EQ(std::stoul(f[1]), i);
        // The face of the segment starting here; the last point repeats the end face.
        EXPECT_EQ(std::stol(f[2]), i + 1 < 20000 ? p.faces[size_t(c)][i] : 7 + c);
        for (int k = 0; k < n; ++k)
          ASSERT_EQ(std::strtod(f[size_t(3 + k)].c_str(), nullptr), p.points[size_t(c)][i](k))
              << line;
      }
    EXPECT_FALSE(std::getline(in, line)) << "extra row: " << line;
  }
}

TEST(IoPaths, LargeOutputIsHandedOnInBoundedPiecesThatJoinToTheWholeText) {
  const Paths p = random_paths(4, 5, 30000, 3);
  for (const char* format : {"csv", "obj", "vect"}) {
    std::string joined;
    size_t pieces = 0, largest = 0;
    write_paths(format, p.views, [&](std::string_view t) {
      ++pieces;
      largest = std::max(largest, t.size());
      joined.append(t);
    });
    EXPECT_EQ(joined, paths_to_text(format, p.views)) << format;
    EXPECT_GT(joined.size(), size_t(6) << 20) << format;
    EXPECT_GE(pieces, joined.size() >> 20) << format;
    EXPECT_LE(largest, (size_t(1) << 20) + 1000) << format;  // 1 MiB and at most one row more
  }
}

TEST(IoPaths, ObjAndVectStructure) {
  const Paths p = random_paths(2, 2, 4, 5);  // R^2: obj pads z = 0
  std::istringstream obj(paths_to_text("obj", p.views));
  std::string line;
  std::getline(obj, line);
  EXPECT_EQ(line, "# spacewalk geodesic paths");
  for (int c = 0; c < 2; ++c)
    for (size_t i = 0; i < 4; ++i) {
      std::getline(obj, line);
      const auto f = split(line, ' ');
      ASSERT_EQ(f.size(), 4u) << line;
      EXPECT_EQ(f[0], "v");
      EXPECT_EQ(std::strtod(f[1].c_str(), nullptr), p.points[size_t(c)][i](0));
      EXPECT_EQ(std::strtod(f[2].c_str(), nullptr), p.points[size_t(c)][i](1));
      EXPECT_EQ(f[3], "0");
    }
  std::getline(obj, line);
  EXPECT_EQ(line, "l 1 2 3 4");
  std::getline(obj, line);
  EXPECT_EQ(line, "l 5 6 7 8");
  EXPECT_FALSE(std::getline(obj, line));

  const Paths q = random_paths(4, 2, 3, 6);
  std::istringstream vect(paths_to_text("vect", q.views));
  std::getline(vect, line);
  EXPECT_EQ(line, "4VECT");
  std::getline(vect, line);
  EXPECT_EQ(line, "2 6 2");  // polylines, vertices, colours
  std::getline(vect, line);
  EXPECT_EQ(line, "3 3 ");
  std::getline(vect, line);
  EXPECT_EQ(line, "1 1 ");
  for (int v = 0; v < 6; ++v) {
    std::getline(vect, line);
    EXPECT_EQ(split(line, ' ').size(), 4u) << line;
  }
  for (int c = 0; c < 2; ++c) {
    std::getline(vect, line);
    EXPECT_EQ(line, "1 0.8 0.2 1");
  }
}

// A dimension the format cannot hold is refused before any text is put; through
// write_paths_output that leaves neither the target changed nor a temporary file.
TEST(IoPaths, RefusedDimensionPutsNothingAndLeavesTheTargetAlone) {
  const Paths p = random_paths(5, 1, 3, 7);
  for (const char* format : {"obj", "vect"}) {
    bool put = false;
    EXPECT_THROW(write_paths(format, p.views, [&](std::string_view) { put = true; }), ArgumentError)
        << format;
    EXPECT_FALSE(put) << format;
  }
  EXPECT_THROW(write_paths("ply", p.views, [](std::string_view) {}), ArgumentError);

  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sw_io_paths_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path target = dir / "paths.obj";
  std::ofstream(target) << "the user's file\n";
  EXPECT_THROW(write_paths_output(target.string(), "obj", p.views, true), ArgumentError);
  std::ifstream in(target);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "the user's file");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()),
            1);  // no temporary
  // A failure in the middle of the output (after text was written) also leaves no trace.
  EXPECT_THROW(write_output(target.string(), true,
                            [](const TextPut& put) {
                              put("half of it");
                              throw IoError("interrupted");
                            }),
               IoError);
  std::ifstream again(target);
  std::getline(again, kept);
  EXPECT_EQ(kept, "the user's file");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

// JSON is serialised through the same pieces (a family's JSON can be 150 MB): the file holds
// exactly j.dump(2) and a newline, for a document of several MiB.
TEST(IoPaths, JsonOutputIsTheDumpWrittenInPieces) {
  const Paths p = random_paths(3, 4, 20000, 9);
  nlohmann::json j;
  j["paths"] = nlohmann::json::array();
  for (const PathView& v : p.views) {
    nlohmann::json one;
    nlohmann::json points = nlohmann::json::array();
    for (const auto& x : *v.points) points.push_back(std::vector<double>(x.data(), x.data() + 3));
    one["path"] = std::move(points);
    one["path_faces"] = *v.simplices;
    one["name"] = "a \"quoted\" name\n";
    j["paths"].push_back(std::move(one));
  }
  const std::string want = j.dump(2) + "\n";
  ASSERT_GT(want.size(), size_t(4) << 20);
  namespace fs = std::filesystem;
  const fs::path file =
      fs::temp_directory_path() / ("sw_io_paths_" + std::to_string(::getpid()) + ".json");
  fs::remove(file);
  write_json_output(file.string(), j, false);
  std::ifstream in(file, std::ios::binary);
  const std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got.size(), want.size());
  EXPECT_TRUE(got == want);
  EXPECT_THROW(write_json_output(file.string(), j, false), IoError);  // exists, no force
  fs::remove(file);
}

TEST(IoPaths, FamilyStreamedInBatchesIsTheKeptFamilyByteForByte) {
  const SimplicialComplex mesh = walktest::torus(1.0, 0.4, 60, 30);
  const WalkMesh wm(mesh);
  FamilyOptions fo;
  fo.count = 37;
  fo.trace.length = 3.0;
  const SurfacePoint start{11, Vec3(0.2, 0.3, 0.5)};
  const Vec2 dir(1, 0);
  const FamilyResult kept = trace_family(wm, start, dir, fo);
  std::vector<PathView> views;
  for (const TraceResult& p : kept.paths)
    views.push_back({p.dimension, &p.path.points, &p.path.simplices, p.end.simplex});
  const std::string whole = paths_to_text("csv", views);
  ASSERT_GT(kept.crossings, 37 * 10);
  for (int threads : {1, 2})
    for (int batch : {1, 5, 37, 100}) {
      fo.threads = threads;
      std::string streamed;
      CsvPathStream csv(wm.dimension(), [&](std::string_view t) { streamed.append(t); });
      int expected_first = 0;
      const FamilyResult r = trace_family_each(
          wm, start, dir, fo, nullptr, nullptr,
          [&](int first, std::span<const TraceResult> members) {
            EXPECT_EQ(first, expected_first);  // in order, every member once
            expected_first += int(members.size());
            for (const TraceResult& p : members)
              csv.add({p.dimension, &p.path.points, &p.path.simplices, p.end.simplex});
          },
          batch);
      csv.finish();
      EXPECT_EQ(expected_first, fo.count);
      EXPECT_TRUE(r.paths.empty());
      EXPECT_EQ(r.crossings, kept.crossings) << threads << " threads, batch " << batch;
      EXPECT_TRUE(streamed == whole) << threads << " threads, batch " << batch;
    }
}
