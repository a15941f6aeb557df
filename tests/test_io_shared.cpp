// An outside collection of real meshes (the folder SPACEWALK_SHARED_DATA names at configure
// time; this file is built only then): every file loads with the vertex/simplex counts its
// README states (polygons fan-triangulated: a polygon of m vertices gives m-2 triangles),
// builds a SimplicialComplex that validate() accepts (with and without welding), has the
// Euler characteristic its topology demands (computed here independently from the raw
// simplices), and passes the fuzz oracle (fuzz/fuzz_oracle.hpp) under its real name.
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/mesh/complex.hpp>

#include <gtest/gtest.h>

#include "../fuzz/fuzz_oracle.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sw::MeshData;

namespace {

struct Expect {
  const char* path;  ///< relative to SPACEWALK_SHARED_DATA
  int N, K;
  int vertices, simplices;
  std::optional<long> euler;  ///< V - E + F (- T) of the raw, unwelded complex
  bool homogeneous = false;
  bool vertex_colors = false, simplex_colors = false;
};

// Counts from the READMEs next to the files; triangles = sum over polygons of (m - 2).
const Expect kFiles[] = {
    {"cgal/non_manifold_face_graph.off", 3, 2, 24, 1 + 10 * 2, {}},
    {"cgal/cube-ouvert.off", 3, 2, 9, 10, {}},
    {"cgal/double-torus-example.off", 3, 2, 231, 202 * 2 + 12 * 3 + 4 * 4 + 2 * 5, -2},
    {"cgal/halfcubes-nonmanifold.off", 3, 2, 32, 34, {}},
    {"keenan-crane-spot/spot_triangulated.obj", 3, 2, 2930, 5856, 2},
    {"keenan-crane-spot/spot_control_mesh.obj", 3, 2, 188, 160 * 2 + 16 * 3 + 4 * 1, 2},
    {"geomview/geom/trapezoid.4d.off", 4, 2, 8, 12, 2, false, false, true},
    {"geomview/geom/trapezoid.4d.off", 3, 2, 8, 12, 2, true, false, true},
    {"geomview/geom/klein8", 3, 2, 2256, 2304 * 2, {}},
    {"geomview/geom/mushroom.off", 3, 2, 226, 208 * 2 + 32, 2, false, false, true},
    {"geomview/geom/catenoid", 3, 2, 420, 800, {}},
    {"geomview/geom/moebius.skel", 3, 1, 288, 208 * 2, {}, false, false, true},
    {"geomview/geom/tri.4d.vect", 4, 1, 3, 3, 0},
    {"geomview/geom/xyz.vect", 3, 1, 19, 1 + 1 + 1 + 1 + 1 + 2 + 1 + 3, {}, false, true, true},
    // 2-skeletons of the regular 4-polytopes: V - E + F (the triangulation of an m-gon adds
    // m-3 edges and m-3 triangles, so chi is that of the polygonal 2-skeleton).
    {"geomview/geom/spherical/simplex.off", 4, 2, 5, 10, 5 - 10 + 10, false, false, true},
    {"geomview/geom/spherical/orthoplex.off", 4, 2, 8, 32, 8 - 24 + 32},
    {"geomview/geom/spherical/hypercube.off", 4, 2, 16, 48, 16 - 32 + 24, false, false, true},
    {"geomview/geom/spherical/octaplex.off", 4, 2, 24, 96, 24 - 96 + 96},
    {"geomview/geom/spherical/tetraplex.off", 4, 2, 120, 1200, 120 - 720 + 1200},
    {"geomview/geom/spherical/dodecaplex.off", 4, 2, 600, 720 * 3, 600 - 1200 + 720},
    {"geomview/geom/spherical/flattorus.mesh", 4, 2, 256, 512, 0},
    {"geomview/NDview/geom/flattorus", 4, 2, 1600, 39 * 39 * 2, 1},  // unwelded: a disc
    {"geomview/NDview/geom/crosscap", 4, 2, 225, 14 * 14 * 2, 1},
    {"geomview/NDview/geom/pluker23col.4d", 4, 2, 61 * 21, 60 * 20 * 2, 1, false, true},
    {"geomview/NDview/geom/klein4d.skel", 4, 1, 64, 48 * 2, {}, false, false, true},
    {"geomview/NDview/geom/hypercube.skel", 4, 1, 16, 24 * 4, {}},
    {"geomview/NDview/geom/4cube", 5, 2, 320 * 4, 320 * 2, 320},  // 320 separate squares
    {"libigl-tutorial-data/bunny.off", 3, 2, 3485, 6966, 2},
    {"libigl-tutorial-data/octopus-low.mesh", 3, 3, 452, 1140, {}},
};

const std::string kShared = SPACEWALK_SHARED_DATA;

/// V - E + F - T over distinct faces of all dimensions of the pure complex (vertices counted
/// only when used). Multi-counted simplices (a SKEL listing an edge twice) count once.
long euler(const MeshData& m) {
  const int k1 = m.K + 1;
  std::set<std::vector<int>> faces[4];
  for (int s = 0; s < m.num_simplices(); ++s) {
    std::vector<int> v(m.simplices.begin() + s * k1, m.simplices.begin() + (s + 1) * k1);
    std::sort(v.begin(), v.end());
    for (int mask = 1; mask < (1 << k1); ++mask) {
      std::vector<int> f;
      for (int i = 0; i < k1; ++i)
        if (mask & (1 << i)) f.push_back(v[i]);
      faces[f.size() - 1].insert(f);
    }
  }
  return long(faces[0].size()) - long(faces[1].size()) + long(faces[2].size()) -
         long(faces[3].size());
}

std::string label(const Expect& e) {
  return std::string(e.path) + (e.homogeneous ? " (homogeneous)" : "");
}

}  // namespace

TEST(IoShared, EveryFileIsListedHere) {
  std::set<std::string> listed;
  for (auto& e : kFiles) listed.insert(e.path);
  for (auto& entry : fs::recursive_directory_iterator(kShared)) {
    if (!entry.is_regular_file()) continue;
    std::string rel = fs::relative(entry.path(), kShared).string();
    if (entry.path().filename() == "README.txt") continue;
    EXPECT_TRUE(listed.count(rel)) << rel << " has no expectation in test_io_shared.cpp";
  }
}

TEST(IoShared, CountsDimensionsAndEuler) {
  for (const Expect& e : kFiles) {
    SCOPED_TRACE(label(e));
    sw::io::ReadOptions o;
    o.homogeneous_4off = e.homogeneous;
    MeshData m;
    ASSERT_NO_THROW(m = sw::io::read_mesh(kShared + "/" + e.path, o));
    EXPECT_EQ(m.N, e.N);
    EXPECT_EQ(m.K, e.K);
    EXPECT_EQ(m.num_vertices(), e.vertices);
    EXPECT_EQ(m.num_simplices(), e.simplices);
    EXPECT_EQ(m.positions.size(), size_t(e.vertices) * e.N);
    EXPECT_EQ(!m.vertex_colors.empty(), e.vertex_colors);
    EXPECT_EQ(!m.simplex_colors.empty(), e.simplex_colors);
    if (e.euler) {
      EXPECT_EQ(euler(m), *e.euler);
    }
  }
}

TEST(IoShared, BuildsAndValidatesWithAndWithoutWelding) {
  for (const Expect& e : kFiles) {
    for (bool weld : {false, true}) {
      SCOPED_TRACE(label(e) + (weld ? " welded" : ""));
      sw::io::ReadOptions o;
      o.homogeneous_4off = e.homogeneous;
      MeshData m = sw::io::read_mesh(kShared + "/" + e.path, o);
      sw::BuildOptions b;
      b.weld = weld;
      sw::SimplicialComplex c;
      ASSERT_NO_THROW(c = sw::SimplicialComplex::build(m, b));
      auto problems = sw::validate(c);
      EXPECT_TRUE(problems.empty())
          << problems.size() << " problems, first: " << (problems.empty() ? "" : problems.front());
      if (!weld) {
        EXPECT_EQ(c.num_simplices(), e.simplices);
      }
    }
  }
}

TEST(IoShared, WeldingRevealsTheDocumentedTopology) {
  auto welded = [](const char* path) {
    sw::BuildOptions b;
    b.weld = true;
    return sw::SimplicialComplex::build(sw::io::read_mesh(kShared + "/" + path), b);
  };
  // README: after welding by position 21 V and one edge shared by 3 faces.
  auto nm = welded("cgal/non_manifold_face_graph.off");
  EXPECT_EQ(nm.num_vertices(), 21);
  EXPECT_EQ(nm.num_nonmanifold_facets(), 1);
  // README: after welding 16 V and 8 edges shared by 3 faces.
  auto hc = welded("cgal/halfcubes-nonmanifold.off");
  EXPECT_EQ(hc.num_vertices(), 16);
  EXPECT_EQ(hc.num_nonmanifold_facets(), 8);
  // The 600-cell's 2-skeleton: every edge in 5 triangles, all non-manifold.
  auto tp = welded("geomview/geom/spherical/tetraplex.off");
  EXPECT_EQ(tp.num_nonmanifold_facets(), 720);
  EXPECT_EQ(tp.num_boundary_facets(), 0);
  // Closed surfaces have no boundary facets.
  for (const char* closed :
       {"libigl-tutorial-data/bunny.off", "geomview/geom/mushroom.off",
        "keenan-crane-spot/spot_triangulated.obj", "geomview/geom/spherical/flattorus.mesh"}) {
    SCOPED_TRACE(closed);
    auto c = welded(closed);
    EXPECT_EQ(c.num_boundary_facets(), 0);
    EXPECT_EQ(c.num_nonmanifold_facets(), 0);
  }
  // The solid octopus: its boundary facets are the 898 boundary triangles of the file.
  auto oc = welded("libigl-tutorial-data/octopus-low.mesh");
  EXPECT_EQ(oc.num_boundary_facets(), 898);
  EXPECT_EQ(oc.num_nonmanifold_facets(), 0);
}

// The fuzz oracle over every file of the collection, read under its real name (so includes
// resolve and the content decides the format).
TEST(IoShared, EveryFilePassesTheFuzzOracle) {
  size_t n = 0;
  for (auto& entry : fs::recursive_directory_iterator(kShared)) {
    const fs::path& f = entry.path();
    if (!entry.is_regular_file() || f.extension() == ".txt") continue;
    SCOPED_TRACE(f.string());
    std::ifstream in(f, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    try {
      sw::fuzz::check_reader_input(bytes, f.string());
    } catch (const sw::fuzz::OracleFailure& e) {
      ADD_FAILURE() << "oracle: " << e.what();
    }
    ++n;
  }
  EXPECT_GE(n, std::size(kFiles) - 1);  // trapezoid.4d.off is listed twice
}
