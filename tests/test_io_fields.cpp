// Scalar fields as manifolds: files written here are read back exactly (PGM, PNG, NRRD raw /
// ASCII / gzip, VTK ASCII / BINARY); the height surface of a grid is a disk (χ = 1), a linear
// field gives a flat surface whose geodesics are straight lines, a volume's Kuhn
// tetrahedralisation is a 3-ball (χ = 1, boundary a 2-sphere) walked straight when flat.
#include <spacewalk/io/field.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/volume.hpp>

#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

using namespace sw;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("sw_fields_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string write(const std::string& name, const std::string& bytes) {
  const fs::path p = dir() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

void put_be(std::string& s, std::uint64_t u, int n) {
  for (int i = n - 1; i >= 0; --i) s.push_back(char((u >> (8 * i)) & 0xff));
}
void put_le(std::string& s, std::uint64_t u, int n) {
  for (int i = 0; i < n; ++i) s.push_back(char((u >> (8 * i)) & 0xff));
}

/// A grey 8-bit PNG built by hand: signature, IHDR, one zlib IDAT (filter byte 0 per row), IEND.
std::string png_grey8(int w, int h, const std::vector<unsigned char>& px) {
  auto chunk = [](std::string& out, const char* type, const std::string& data) {
    put_be(out, data.size(), 4);
    std::string td = std::string(type, 4) + data;
    out += td;
    put_be(out, crc32(0, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size())), 4);
  };
  std::string out("\x89PNG\r\n\x1a\n", 8), ihdr;
  put_be(ihdr, w, 4);
  put_be(ihdr, h, 4);
  ihdr += std::string("\x08\x00\x00\x00\x00", 5);  // 8 bit, grey, deflate, filter 0, no interlace
  chunk(out, "IHDR", ihdr);
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw.push_back('\0');
    for (int x = 0; x < w; ++x) raw.push_back(char(px[size_t(y * w + x)]));
  }
  uLongf n = compressBound(uLong(raw.size()));
  std::string z(n, '\0');
  compress(reinterpret_cast<Bytef*>(z.data()), &n, reinterpret_cast<const Bytef*>(raw.data()),
           uLong(raw.size()));
  z.resize(n);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

std::string gzip(const std::string& raw) {
  z_stream s{};
  deflateInit2(&s, 6, Z_DEFLATED, 31, 8, Z_DEFAULT_STRATEGY);  // 31: gzip wrapper
  std::string out(deflateBound(&s, uLong(raw.size())) + 32, '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  s.avail_in = uInt(raw.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = uInt(out.size());
  deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  return out;
}

/// V − E + F of the boundary triangles (facets used by one tetrahedron).
long long boundary_euler(const MeshData& m) {
  std::map<std::array<Index, 3>, int> faces;
  for (size_t t = 0; t < m.simplices.size(); t += 4)
    for (int o = 0; o < 4; ++o) {
      std::array<Index, 3> f;
      for (int k = 0, j = 0; k < 4; ++k)
        if (k != o) f[size_t(j++)] = m.simplices[t + size_t(k)];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  std::set<std::pair<Index, Index>> edges;
  std::set<Index> verts;
  long long F = 0;
  for (const auto& [f, n] : faces) {
    if (n != 1) continue;
    ++F;
    verts.insert(f.begin(), f.end());
    edges.insert({f[0], f[1]});
    edges.insert({f[0], f[2]});
    edges.insert({f[1], f[2]});
  }
  return static_cast<long long>(verts.size()) - static_cast<long long>(edges.size()) + F;
}

}  // namespace

TEST(Fields, PgmAsciiAndBinaryReadBackExactly) {
  const auto a = io::read_field(write("a.pgm", "P2\n# comment\n3 2\n255\n0 10 20\n30 40 255\n"));
  EXPECT_EQ(a.dimension, 2);
  EXPECT_EQ(a.size[0], 3);
  EXPECT_EQ(a.size[1], 2);
  const double want[] = {0, 10, 20, 30, 40, 255};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a.values[size_t(i)], want[i] / 255.0);
  std::string b = "P5 2 2 65535\n";
  for (std::uint64_t v : {0u, 1u, 65534u, 65535u}) put_be(b, v, 2);
  const auto f = io::read_field(write("b.pgm", b));
  EXPECT_EQ(f.values[1], 1 / 65535.0);
  EXPECT_EQ(f.values[3], 1.0);
  std::string c = "P5\n2 2\n200\n";
  c += std::string("\x00\x64\xc8\x01", 4);
  EXPECT_EQ(io::read_field(write("c.pgm", c)).values[1], 100 / 200.0);
}

TEST(Fields, PngReadBackExactly) {
  std::vector<unsigned char> px{0, 51, 102, 153, 204, 255};
  const auto f = io::read_field(write("g.png", png_grey8(3, 2, px)));
  ASSERT_EQ(f.values.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(f.values[i], px[i] / 255.0);
}

TEST(Fields, NrrdRawAsciiGzipAndVtkReadBackExactly) {
  // 3×2×2 volume, values v = i + 10 j + 100 k − 0.5.
  std::vector<double> v;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) v.push_back(i + 10 * j + 100 * k - 0.5);
  const std::string hdr = "NRRD0004\n# made by hand\ntype: double\ndimension: 3\nsizes: 3 2 2\n";
  std::string le, be, ascii, f32be;
  for (double x : v) {
    put_le(le, std::bit_cast<std::uint64_t>(x), 8);
    put_be(be, std::bit_cast<std::uint64_t>(x), 8);
    ascii += std::to_string(x) + (ascii.size() % 3 ? "\n" : " ");
    put_be(f32be, std::bit_cast<std::uint32_t>(float(x)), 4);
  }
  const std::vector<std::string> files = {
      write("le.nrrd", hdr + "endian: little\nencoding: raw\nspacings: 1 2 0.5\n\n" + le),
      write("be.nrrd", hdr + "endian: big\nencoding: raw\n\n" + be),
      write("a.nrrd", hdr + "encoding: ascii\n\n" + ascii),
      write("z.nrrd", hdr + "endian: little\nencoding: gzip\n\n" + gzip(le)),
      write("a.vtk",
            "# vtk DataFile Version 3.0\nfield\nASCII\nDATASET STRUCTURED_POINTS\n"
            "DIMENSIONS 3 2 2\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 12\n"
            "SCALARS f double 1\nLOOKUP_TABLE default\n" +
                ascii),
      write("b.vtk",
            "# vtk DataFile Version 3.0\nfield\nBINARY\nDATASET STRUCTURED_POINTS\n"
            "DIMENSIONS 3 2 2\nSPACING 1 1 1\nPOINT_DATA 12\nSCALARS f float\n"
            "LOOKUP_TABLE default\n" +
                f32be)};
  for (const auto& p : files) {
    const auto f = io::read_field(p);
    EXPECT_EQ(f.dimension, 3) << p;
    ASSERT_EQ(f.values.size(), v.size()) << p;
    for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(f.values[i], v[i]) << p << " " << i;
  }
  const auto sp = io::read_field(files[0]);
  EXPECT_EQ(sp.spacing[1], 2.0);
  EXPECT_EQ(sp.spacing[2], 0.5);
}

TEST(Fields, BadHeadersNameFileAndLine) {
  struct Bad {
    std::string name, bytes, where;
  };
  const std::vector<Bad> bad = {
      {"w.pgm", "P2\n3 x\n", ":2:"},
      {"m.pgm", "P2 2 2 0\n0 0 0 0\n", ":1:"},
      {"short.pgm", "P5 4 4 255\nab", ":2:"},
      {"big.pgm", "P5 100000000 100000000 255\n", ":1:"},
      {"e.nrrd", "NRRD0004\ntype: float\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n1234", ":5:"},
      {"d.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2\nencoding: raw\n\n", ":4:"},
      {"x.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\n", ":4:"},
      {"g.nrrd", "NRRD0004\ntype: uchar\nsizes: 4000 4000\ndimension: 2\nencoding: gz\n\nxx",
       ":7:"},
      {"t.nrrd", "NRRD0004\ntype: quaternion\n", ":2:"},
      {"q.nrrd", "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: ascii\n\n1 2 x 4\n",
       ":7:"},
      {"n.nrrd", "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: ascii\n\n1 2 3\n",
       ":7:"},
      {"v.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n", ":4:"},
      {"p.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\n"
       "POINT_DATA 5\nSCALARS s float\n1 2 3 4 5\n",
       ":7:"},
      {"nan.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\n"
       "POINT_DATA 4\nSCALARS s float\n1 2\nnan 4\n",
       ":9:"},
      {"twice.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
       "DIMENSIONS 2 2 2\n",
       ":6:"},
      {"junk.bin", "hello", ":1:"},
  };
  for (const auto& b : bad) {
    try {
      io::read_field(write(b.name, b.bytes));
      ADD_FAILURE() << b.name << " was accepted";
    } catch (const ParseError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find(b.name + b.where), std::string::npos) << w;
    }
  }
}

TEST(Fields, HeightSurfaceOfAGridIsADisk) {
  io::ScalarField f;
  f.size = {7, 5, 1};
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i) f.values.push_back(std::sin(i) * std::cos(j));
  for (int step : {1, 2, 3}) {
    const auto c = SimplicialComplex::build(io::field_mesh(f, {2.0, step}));
    const auto t = compute_topology(c);
    EXPECT_EQ(c.ambient_dimension(), 3);
    EXPECT_EQ(t.euler_characteristic, 1) << step;
    EXPECT_EQ(t.boundary_components, 1);
    EXPECT_TRUE(t.manifold);
    EXPECT_TRUE(t.orientable);
    // Heights are s·f exactly at the kept samples; the longest side has length 1.
    EXPECT_EQ(c.position(1)(2), 2.0 * f.values[size_t(step)]);
    EXPECT_EQ(t.bbox_max(0), 1.0);
  }
}

TEST(Fields, LinearFieldIsFlatAndItsGeodesicsAreStraight) {
  io::ScalarField f;
  f.size = {21, 17, 1};
  for (int j = 0; j < 17; ++j)
    for (int i = 0; i < 21; ++i) f.values.push_back(0.3 * i - 0.2 * j);
  const auto c = SimplicialComplex::build(io::field_mesh(f, {0.05, 1}));
  const walk::WalkMesh wm(c);
  walk::SurfacePoint sp{300, Vec3(0.2, 0.3, 0.5)};
  walk::TraceOptions o;
  o.length = 0.25;
  for (double ang : {0.1, 1.0, 2.5, 4.0}) {
    const Vec d = Vec3(std::cos(ang), std::sin(ang), 0);
    const auto r = walk::trace_geodesic(wm, sp, wm.project(sp.face, d), o);
    ASSERT_EQ(r.stopped, walk::StopReason::kLength);
    EXPECT_GT(r.crossings, 3);
    // A straight line in R^3: every path point on the chord, chord length = arc length.
    const Vec a = r.start_point, b = r.end_point;
    EXPECT_NEAR((b - a).norm(), 0.25, 1e-12);
    for (size_t k = 0; k < r.path.size(); ++k) {
      const Vec p = r.path[k];
      const Vec q = a + (p - a).dot(b - a) / (b - a).squaredNorm() * (b - a);
      EXPECT_LT((p - q).norm(), 1e-12);
    }
  }
}

TEST(Fields, VolumeIsATetrahedralThreeBallWalkedStraightWhenFlat) {
  io::ScalarField f;
  f.dimension = 3;
  f.size = {5, 4, 6};
  f.spacing = {1.0, 1.5, 1.0};
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) f.values.push_back(0.1 * i + 0.2 * j - 0.3 * k);
  const MeshData m = io::field_mesh(f);
  EXPECT_EQ(m.N, 4);
  EXPECT_EQ(m.num_simplices(), 6 * 4 * 3 * 5);
  EXPECT_EQ(boundary_euler(m), 2);  // the boundary is a 2-sphere
  const auto c = SimplicialComplex::build(m);
  const auto t = compute_topology(c);
  EXPECT_EQ(t.euler_characteristic, 1);
  EXPECT_EQ(t.boundary_components, 1);
  EXPECT_TRUE(t.manifold);
  EXPECT_TRUE(t.orientable);
  // Consistent orientation: every Kuhn tetrahedron has the same sign of det in (x, y, z).
  for (Index s = 0; s < c.num_simplices(); ++s) {
    Mat3 e;
    for (int k = 0; k < 3; ++k)
      e.col(k) = (c.position(c.simplex(s)[k + 1]) - c.position(c.simplex(s)[0])).head<3>();
    EXPECT_GT(e.determinant(), 0) << s;
  }
  // A linear field's graph is a flat 3-manifold: the volume walker goes straight.
  walk::VolumeWalker w(c);
  walk::VolumeStart st;
  // Start at the centre of the tetrahedron nearest the middle of the box (whatever the
  // tetrahedra's numbering), so the walk stays inside.
  Vec mid = Vec::Zero(4);
  for (Index v = 0; v < c.num_vertices(); ++v) mid += c.position(v) / double(c.num_vertices());
  double nearest = 1e300;
  for (Index s = 0; s < c.num_simplices(); ++s) {
    Vec g = Vec::Zero(4);
    for (Index v : c.simplex(s)) g += 0.25 * c.position(v);
    if ((g - mid).norm() < nearest) nearest = (g - mid).norm(), st.tet = s;
  }
  Vec d(4);
  d << 0.5, 0.3, 0.2, 0.5 * 0.1 * 5 + 0.3 * 0.2 * 5 * 1 / 1.5 - 0.2 * 0.3 * 5;
  st.direction = d.normalized();
  const auto r = w.walk(st, 0.4);
  EXPECT_EQ(r.stopped, walk::StopReason::kLength);
  EXPECT_GT(r.crossings, 3);
  const Vec a = r.start_point, b = r.end_point;
  EXPECT_NEAR((b - a).norm(), r.length, 1e-12);
  for (size_t k = 0; k < r.path.size(); ++k) {
    const Vec p = r.path[k];
    const Vec q = a + (p - a).dot(b - a) / (b - a).squaredNorm() * (b - a);
    EXPECT_LT((p - q).norm(), 1e-12);
  }
}

TEST(Fields, OpenMeshFieldSpec) {
  const std::string p = write("h.pgm", "P2 4 3 10\n0 1 2 3\n4 5 6 7\n8 9 10 0\n");
  const auto c = open_mesh("field:" + p + ",scale=3,step=2");
  EXPECT_EQ(c.simplex_dimension(), 2);
  EXPECT_EQ(c.num_vertices(), 3 * 2);  // x: 0, 2, 3; y: 0, 2
  EXPECT_EQ(c.position(1)(2), 3.0 * (2 / 10.0));
  EXPECT_THROW(open_mesh("field:" + p + ",scale=abc"), ArgumentError);
  EXPECT_THROW(open_mesh("field:" + p + ",step=0"), ArgumentError);
  EXPECT_THROW(open_mesh("field:/nonexistent.pgm"), ArgumentError);
  EXPECT_THROW(open_mesh("field:" + write("one.pgm", "P2 2 1 1\n0 1\n")), ParseError);
}

TEST(Fields, ExampleFilesOpenAsManifolds) {
  const std::string d = std::string(SPACEWALK_TEST_DIR) + "/data/fields/";
  const auto hills = open_mesh("field:" + d + "hills.pgm,scale=0.3");
  EXPECT_EQ(hills.ambient_dimension(), 3);
  EXPECT_EQ(compute_topology(hills).euler_characteristic, 1);
  const auto blobs = open_mesh("field:" + d + "two-blobs.nrrd,scale=0.5,step=2");
  EXPECT_EQ(blobs.ambient_dimension(), 4);
  EXPECT_EQ(blobs.num_vertices(), 13 * 13 * 13);  // 0, 2, …, 22 and the last sample 23
  const auto t = compute_topology(blobs);
  EXPECT_EQ(t.euler_characteristic, 1);
  EXPECT_TRUE(t.manifold);
  EXPECT_EQ(boundary_euler(blobs.to_data()), 2);
  walk::VolumeWalker w(blobs);
  walk::VolumeStart st;
  st.tet = blobs.num_simplices() / 2;
  st.direction = Vec4(1, 0.2, 0.1, 0);
  const auto r = w.walk(st, 0.3);
  EXPECT_GT(r.crossings, 5);
  EXPECT_NEAR(r.length, 0.3, 1e-12);
}
