// Round trips through every writer: write -> read gives identical counts, simplices and
// coordinates (to 1e-15 relative; in fact bit-identical, since text uses shortest round-trip
// decimals and binary PLY stores doubles), and colours where the format keeps them.
// Formats that cannot hold a mesh refuse it with IoError; write_mesh never overwrites
// without force and leaves no temporary file behind.
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using sw::MeshData;
using sw::io::Format;

namespace {

/// Awkward coordinates: thirds, tiny and huge magnitudes, negative zero.
double coord(int v, int i) {
  const double a[] = {1.0 / 3.0, -2.5e10, 1e-300, 0.1, -0.0, 7.0, M_PI, -1.0 / 7.0, 123456.789};
  return a[(v * 5 + i * 3) % 9] * (1 + v) + i;
}

MeshData make(int N, int K, bool colors) {
  MeshData m;
  m.N = N;
  m.K = K;
  const int nv = 9;
  for (int v = 0; v < nv; ++v)
    for (int i = 0; i < N; ++i) m.positions.push_back(coord(v, i));
  if (K == 1) {
    // a closed square loop 0-1-2-3, an open path 4-5-6, then vertices 7 and 8 alone
    m.simplices = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6};
  } else if (K == 2) {
    m.simplices = {0, 1, 2, 0, 2, 3, 4, 5, 6, 3, 7, 8, 1, 2, 8};
  } else {
    m.simplices = {0, 1, 2, 3, 1, 2, 3, 4, 5, 6, 7, 8};
  }
  if (colors) {
    // multiples of 1/255 survive PLY's byte colours exactly
    for (int v = 0; v < nv; ++v)
      for (int c = 0; c < 4; ++c)
        m.vertex_colors.push_back(float((v * 37 + c * 91) % 256) / 255.0f);
    for (int s = 0; s < m.num_simplices(); ++s)
      for (int c = 0; c < 4; ++c)
        m.simplex_colors.push_back(float((s * 53 + c * 29) % 256) / 255.0f);
  }
  return m;
}

bool can_hold(Format f, int N, int K) {
  switch (f) {
    case Format::kOff:
    case Format::kNoff:
      return K == 2;
    case Format::kObj:
      return (N == 3 || N == 4) && K <= 2;
    case Format::kPlyAscii:
    case Format::kPlyBinary:
      return K <= 2;
    case Format::kVect:
      return K == 1;
    case Format::kMedit:
      return N == 2 || N == 3;
    case Format::kSimplex:
      return true;
    default:
      return false;
  }
}

const char* extension(Format f) {
  switch (f) {
    case Format::kOff:
    case Format::kNoff:
      return ".off";
    case Format::kObj:
      return ".obj";
    case Format::kPlyAscii:
    case Format::kPlyBinary:
      return ".ply";
    case Format::kVect:
      return ".vect";
    case Format::kMedit:
      return ".mesh";
    default:
      return ".swc";
  }
}

void expect_same_geometry(const MeshData& a, const MeshData& b) {
  ASSERT_EQ(a.N, b.N);
  ASSERT_EQ(a.K, b.K);
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.num_simplices(), b.num_simplices());
  EXPECT_EQ(a.simplices, b.simplices);
  for (size_t i = 0; i < a.positions.size(); ++i) {
    double x = a.positions[i], y = b.positions[i];
    EXPECT_LE(std::abs(x - y), 1e-15 * std::max(1.0, std::abs(x))) << "coordinate " << i;
    EXPECT_EQ(x, y) << "coordinate " << i << " not bit-identical";
  }
}

class TempDir {
 public:
  TempDir() {
    char t[] = "/tmp/sw_io_test_XXXXXX";
    path_ = mkdtemp(t);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& f) const { return path_ + "/" + f; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

TEST(IoRoundTrip, EveryWriterEveryShape) {
  const Format formats[] = {Format::kOff,       Format::kNoff, Format::kObj,   Format::kPlyAscii,
                            Format::kPlyBinary, Format::kVect, Format::kMedit, Format::kSimplex};
  int tried = 0, refused = 0;
  for (Format f : formats)
    for (int N : {2, 3, 4, 5, 16})
      for (int K : {1, 2, 3})
        for (bool colors : {false, true}) {
          if (K >= N + 1 && K > 1) continue;
          MeshData m = make(N, K, colors);
          SCOPED_TRACE(sw::io::format_name(f) + " N=" + std::to_string(N) +
                       " K=" + std::to_string(K) + (colors ? " coloured" : ""));
          if (!can_hold(f, N, K)) {
            EXPECT_THROW(sw::io::write_mesh_to_string(m, f), sw::IoError);
            ++refused;
            continue;
          }
          std::string text = sw::io::write_mesh_to_string(m, f);
          MeshData r;
          ASSERT_NO_THROW(r = sw::io::read_mesh_from_memory(text, std::string("rt") + extension(f)))
              << text.substr(0, 400);
          expect_same_geometry(m, r);
          ++tried;
          if (!colors) {
            EXPECT_TRUE(r.vertex_colors.empty());
            continue;
          }
          // Which colours each format keeps.
          bool keeps_vertex = f == Format::kOff || f == Format::kNoff || f == Format::kPlyAscii ||
                              f == Format::kPlyBinary || f == Format::kVect ||
                              f == Format::kSimplex;
          bool keeps_simplex = f == Format::kOff || f == Format::kNoff || f == Format::kPlyAscii ||
                               f == Format::kPlyBinary || f == Format::kSimplex;
          if (keeps_vertex) {
            EXPECT_EQ(r.vertex_colors, m.vertex_colors);
          }
          if (keeps_simplex) {
            EXPECT_EQ(r.simplex_colors, m.simplex_colors);
          }
          if (f == Format::kObj && N == 3) {  // r g b kept, alpha becomes 1
            ASSERT_EQ(r.vertex_colors.size(), m.vertex_colors.size());
            for (size_t i = 0; i < m.vertex_colors.size(); ++i)
              EXPECT_EQ(r.vertex_colors[i], i % 4 == 3 ? 1.0f : m.vertex_colors[i]);
          }
        }
  EXPECT_GT(tried, 40);
  EXPECT_GT(refused, 20);
}

TEST(IoRoundTrip, HeaderNamesDimension) {
  EXPECT_EQ(sw::io::write_mesh_to_string(make(3, 2, false), Format::kOff).rfind("OFF\n", 0), 0u);
  EXPECT_EQ(sw::io::write_mesh_to_string(make(4, 2, false), Format::kOff).rfind("4OFF\n", 0), 0u);
  EXPECT_EQ(sw::io::write_mesh_to_string(make(5, 2, false), Format::kOff).rfind("nOFF\n5\n", 0),
            0u);
  EXPECT_EQ(sw::io::write_mesh_to_string(make(3, 2, false), Format::kNoff).rfind("nOFF\n3\n", 0),
            0u);
  EXPECT_EQ(sw::io::write_mesh_to_string(make(3, 2, true), Format::kOff).rfind("COFF\n", 0), 0u);
  EXPECT_EQ(sw::io::write_mesh_to_string(make(4, 1, false), Format::kVect).rfind("4VECT\n", 0), 0u);
  // The closed loop is written as one closed polyline (negative count).
  std::string v = sw::io::write_mesh_to_string(make(3, 1, false), Format::kVect);
  EXPECT_NE(v.find("\n-4 3 1 1\n"), std::string::npos) << v;
}

TEST(IoWrite, RefusesOverwriteUnlessForceAndLeavesNoTemp) {
  TempDir dir;
  const std::string p = dir / "a.off";
  MeshData m = make(3, 2, false);
  sw::io::write_mesh(m, p);
  MeshData r = sw::io::read_mesh(p);
  expect_same_geometry(m, r);
  EXPECT_THROW(sw::io::write_mesh(make(4, 2, false), p), sw::IoError);
  EXPECT_EQ(sw::io::read_mesh(p).N, 3);  // untouched
  sw::io::WriteOptions force;
  force.force = true;
  sw::io::write_mesh(make(4, 2, false), p, force);
  EXPECT_EQ(sw::io::read_mesh(p).N, 4);
  // A format that cannot hold the mesh fails before anything is written.
  EXPECT_THROW(sw::io::write_mesh(make(3, 3, false), dir / "t.off"), sw::IoError);
  EXPECT_FALSE(fs::exists(dir / "t.off"));
  EXPECT_THROW(sw::io::write_mesh(m, dir / "a.unknown"), sw::IoError);
  // Explicit format overrides the extension.
  sw::io::WriteOptions asc;
  asc.format = Format::kPlyAscii;
  sw::io::write_mesh(m, dir / "b.txt", asc);
  std::ifstream in(dir / "b.txt");
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(second, "format ascii 1.0");
  int files = 0;
  for (auto& e : fs::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 2);
  EXPECT_THROW(sw::io::write_mesh(m, "/nonexistent-dir/x.off"), sw::IoError);
}

TEST(IoWrite, FormatNames) {
  for (Format f : {Format::kOff, Format::kNoff, Format::kObj, Format::kPlyAscii, Format::kPlyBinary,
                   Format::kVect, Format::kMedit, Format::kSimplex, Format::kStlBinary,
                   Format::kStlAscii, Format::kVtk, Format::kVtkBinary})
    EXPECT_EQ(sw::io::parse_format(sw::io::format_name(f)), f);
  EXPECT_EQ(sw::io::parse_format("ply"), Format::kPlyBinary);
  EXPECT_EQ(sw::io::parse_format("stl"), Format::kStlBinary);
  EXPECT_EQ(sw::io::parse_format("vtk"), Format::kVtk);
  EXPECT_THROW(sw::io::parse_format("vtu"), sw::ArgumentError);
  EXPECT_EQ(sw::io::format_from_extension("x/y.STL"), Format::kStlBinary);
  EXPECT_EQ(sw::io::format_from_extension("x/y.vtk"), Format::kVtk);
  EXPECT_EQ(sw::io::format_from_extension("x/y.PLY"), Format::kPlyBinary);
  EXPECT_EQ(sw::io::format_from_extension("x/y.swc"), Format::kSimplex);
  EXPECT_EQ(sw::io::format_from_extension("x/y"), Format::kAuto);
}
