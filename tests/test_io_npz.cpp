// io/npz: NumPy arrays in a .npz archive. The oracle is the ZIP and .npy specifications: the
// archive is read back here by a reader written from them (local headers, CRC-32 by zlib,
// central directory, end records, ZIP64 fields), every array's header is the dict numpy
// writes and its bytes are the bytes given. The paths of a family written as .npz by the CLI
// are the rows of its CSV, number for number, and an archive streamed batch by batch is the
// whole one byte for byte. (tests/python reads the same files with numpy.)
#include "walk_meshes.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/npz.hpp>
#include <spacewalk/io/paths.hpp>

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace sw;
using namespace sw::io;

namespace {

std::uint64_t le(const std::string& s, size_t at, int bytes) {
  if (at + size_t(bytes) > s.size()) throw std::runtime_error("read past the end");
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= std::uint64_t(std::uint8_t(s[at + size_t(i)])) << (8 * i);
  return v;
}

struct Member {
  std::string header;  // the .npy header (magic, version, length, dict)
  std::string data;    // the array's bytes
  bool zip64 = false;
};

/// The members of a stored (uncompressed) ZIP archive, checked against the specification:
/// signatures, the central directory agreeing with the local headers, CRC-32, and the end
/// records (ZIP64 ones where the archive has them).
std::map<std::string, Member> read_zip(const std::string& z) {
  // End of central directory: the last 22 bytes (no comment is written).
  EXPECT_GE(z.size(), 22u);
  const size_t eocd = z.size() - 22;
  EXPECT_EQ(le(z, eocd, 4), 0x06054b50u);
  std::uint64_t count = le(z, eocd + 10, 2), cd_size = le(z, eocd + 12, 4),
                cd_offset = le(z, eocd + 16, 4);
  if (eocd >= 20 && le(z, eocd - 20, 4) == 0x07064b50u) {  // ZIP64 locator and record
    const size_t rec = size_t(le(z, eocd - 20 + 8, 8));
    EXPECT_EQ(le(z, rec, 4), 0x06064b50u);
    EXPECT_EQ(le(z, rec + 4, 8), 44u);
    EXPECT_EQ(rec + 56, eocd - 20);
    count = le(z, rec + 32, 8);
    cd_size = le(z, rec + 40, 8);
    cd_offset = le(z, rec + 48, 8);
  }
  EXPECT_EQ(cd_offset + cd_size, eocd - (le(z, eocd - 20, 4) == 0x07064b50u ? 76 : 0));
  std::map<std::string, Member> out;
  size_t at = size_t(cd_offset);
  for (std::uint64_t k = 0; k < count; ++k) {
    EXPECT_EQ(le(z, at, 4), 0x02014b50u);
    EXPECT_EQ(le(z, at + 10, 2), 0u);  // stored
    const std::uint32_t crc = std::uint32_t(le(z, at + 16, 4));
    std::uint64_t csize = le(z, at + 20, 4), usize = le(z, at + 24, 4);
    const size_t nlen = size_t(le(z, at + 28, 2)), xlen = size_t(le(z, at + 30, 2)),
                 clen = size_t(le(z, at + 32, 2));
    std::uint64_t offset = le(z, at + 42, 4);
    const std::string name = z.substr(at + 46, nlen);
    Member m;
    if (xlen > 0) {  // ZIP64 extra: the fields written as 0xffffffff, in order
      size_t x = at + 46 + nlen;
      EXPECT_EQ(le(z, x, 2), 1u);
      x += 4;
      if (usize == 0xffffffffu) usize = le(z, x, 8), x += 8;
      if (csize == 0xffffffffu) csize = le(z, x, 8), x += 8;
      if (offset == 0xffffffffu) offset = le(z, x, 8), x += 8;
      m.zip64 = true;
    }
    EXPECT_EQ(csize, usize);
    // The local header says the same.
    const size_t lh = size_t(offset);
    EXPECT_EQ(le(z, lh, 4), 0x04034b50u);
    EXPECT_EQ(le(z, lh + 14, 4), crc);
    const size_t lnlen = size_t(le(z, lh + 26, 2)), lxlen = size_t(le(z, lh + 28, 2));
    EXPECT_EQ(z.substr(lh + 30, lnlen), name);
    if (m.zip64) {
      EXPECT_EQ(le(z, lh + 30 + lnlen, 2), 1u);
      EXPECT_EQ(le(z, lh + 30 + lnlen + 4, 8), usize);
    } else {
      EXPECT_EQ(le(z, lh + 22, 4), usize);
    }
    const std::string body = z.substr(lh + 30 + lnlen + lxlen, size_t(usize));
    EXPECT_EQ(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size())), crc)
        << name;
    // The .npy inside: magic, version 1.0, header length, header padded to 64 bytes.
    EXPECT_EQ(body.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    const size_t hlen = size_t(le(body, 8, 2));
    m.header = body.substr(0, 10 + hlen);
    m.data = body.substr(10 + hlen);
    EXPECT_EQ(m.header.size() % 64, 0u);
    EXPECT_EQ(m.header.back(), '\n');
    out[name] = m;
    at += 46 + nlen + xlen + clen;
  }
  EXPECT_EQ(at, cd_offset + cd_size);
  return out;
}

std::string npz_text(const std::vector<NpyArray>& arrays, bool zip64 = false) {
  std::string s;
  write_npz(
      arrays, [&](std::string_view t) { s.append(t); }, zip64);
  return s;
}

std::string_view bytes(const void* p, size_t n) {
  return {static_cast<const char*>(p), n};
}

/// The dict of a .npy header (after the 10-byte prefix), trailing padding removed.
std::string dict_of(const std::string& header) {
  std::string d = header.substr(10);
  while (!d.empty() && (d.back() == ' ' || d.back() == '\n')) d.pop_back();
  return d;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int run(const std::string& cmd) {
  return std::system(cmd.c_str());
}

std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() /
           ("spacewalk_npz_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(IoNpz, HeadersAreTheDictsNumpyWrites) {
  EXPECT_EQ(dict_of(npy_header(NpyArray::Type::kFloat64, {1122000, 3})),
            "{'descr': '<f8', 'fortran_order': False, 'shape': (1122000, 3), }");
  EXPECT_EQ(dict_of(npy_header(NpyArray::Type::kInt64, {2501})),
            "{'descr': '<i8', 'fortran_order': False, 'shape': (2501,), }");
  EXPECT_EQ(dict_of(npy_header(NpyArray::Type::kInt32, {})),
            "{'descr': '<i4', 'fortran_order': False, 'shape': (), }");
  for (const auto& shape : {std::vector<std::int64_t>{}, {0}, {7, 4}, {1, 2, 3}}) {
    const std::string h = npy_header(NpyArray::Type::kFloat64, shape);
    EXPECT_EQ(h.size() % 64, 0u);
    EXPECT_EQ(le(h, 8, 2), h.size() - 10);
  }
  EXPECT_THROW(npy_header(NpyArray::Type::kFloat64, {-1}), ArgumentError);
}

TEST(IoNpz, ArchiveReadsBackByTheSpecificationWithAndWithoutZip64) {
  const std::vector<double> x = {1.5, -0.0, 1e-300, -3.25, 7, 8};
  const std::vector<std::int64_t> i = {0, 2, 3};
  const std::vector<std::int32_t> f = {5, -1, 9};
  // The points in two pieces: a member is the pieces one after another.
  const std::vector<NpyArray> arrays = {
      {"points", NpyArray::Type::kFloat64, {3, 2}, {bytes(x.data(), 16), bytes(x.data() + 2, 32)}},
      {"index", NpyArray::Type::kInt64, {3}, {bytes(i.data(), 24)}},
      {"faces", NpyArray::Type::kInt32, {3}, {bytes(f.data(), 12)}},
      {"empty", NpyArray::Type::kFloat64, {0, 3}, {}}};
  for (bool zip64 : {false, true}) {
    const std::string z = npz_text(arrays, zip64);
    const auto m = read_zip(z);
    ASSERT_EQ(m.size(), 4u);
    EXPECT_EQ(m.at("points.npy").data, std::string(bytes(x.data(), 48)));
    EXPECT_EQ(m.at("index.npy").data, std::string(bytes(i.data(), 24)));
    EXPECT_EQ(m.at("faces.npy").data, std::string(bytes(f.data(), 12)));
    EXPECT_EQ(m.at("empty.npy").data, "");
    EXPECT_EQ(dict_of(m.at("points.npy").header),
              "{'descr': '<f8', 'fortran_order': False, 'shape': (3, 2), }");
    EXPECT_EQ(m.at("points.npy").zip64, zip64);
    // The same arrays give the same bytes (a fixed date, no time stamp).
    EXPECT_EQ(z, npz_text(arrays, zip64));
  }
}

TEST(IoNpz, ArraysThatDoNotFitTheirShapePutNothing) {
  const std::vector<double> x(5, 1.0);
  std::string out;
  const TextPut put = [&](std::string_view t) { out.append(t); };
  EXPECT_THROW(write_npz({{"a", NpyArray::Type::kFloat64, {2, 3}, {bytes(x.data(), 40)}}}, put),
               ArgumentError);
  EXPECT_THROW(write_npz({{"a", NpyArray::Type::kFloat64, {1}, {bytes(x.data(), 8)}},
                          {"a", NpyArray::Type::kFloat64, {1}, {bytes(x.data(), 8)}}},
                         put),
               ArgumentError);
  EXPECT_THROW(write_npz({{"a", NpyArray::Type::kFloat64, {-2}, {}}}, put), ArgumentError);
  PathArrays bad;
  bad.dimension = 3;
  bad.points.assign(6, 0.0);
  bad.faces.assign(3, 0);  // three faces, two points
  bad.offsets = {0, 3};
  EXPECT_THROW(write_paths_npz(bad, put), ArgumentError);
  EXPECT_TRUE(out.empty());
}

TEST(IoNpz, PathArraysAreWrittenAsPointsIndexAndFaces) {
  PathArrays a;
  a.dimension = 4;
  for (int k = 0; k < 2 * 4 + 3 * 4; ++k) a.points.push_back(0.25 * k - 1);
  a.offsets = {0, 2, 2, 5};  // an empty path in the middle
  a.faces = {4, 4, 9, 10, 11};
  std::string z;
  write_paths_npz(a, [&](std::string_view t) { z.append(t); });
  const auto m = read_zip(z);
  EXPECT_EQ(dict_of(m.at("points.npy").header),
            "{'descr': '<f8', 'fortran_order': False, 'shape': (5, 4), }");
  EXPECT_EQ(dict_of(m.at("index.npy").header),
            "{'descr': '<i8', 'fortran_order': False, 'shape': (4,), }");
  EXPECT_EQ(dict_of(m.at("faces.npy").header),
            "{'descr': '<i4', 'fortran_order': False, 'shape': (5,), }");
  EXPECT_EQ(m.at("points.npy").data,
            std::string(bytes(a.points.data(), a.points.size() * sizeof(double))));
  EXPECT_EQ(m.at("index.npy").data, std::string(bytes(a.offsets.data(), 4 * 8)));
  EXPECT_EQ(m.at("faces.npy").data, std::string(bytes(a.faces.data(), 5 * 4)));
}

// A family streamed batch by batch (NpzPathStream: the points put as they come, their headers
// rewritten at the end) is the archive of the whole family byte for byte, with and without
// ZIP64 records: batches of different sizes, an empty batch, an empty path.
TEST(IoNpz, StreamedArchiveIsTheWholeArchiveByteForByte) {
  std::vector<PathArrays> batches(4);
  PathArrays whole;
  whole.dimension = 4;
  double x = -2;
  Index face = 7;
  for (size_t b = 0; b < batches.size(); ++b) {
    PathArrays& a = batches[b];
    a.dimension = 4;
    const size_t paths = b == 1 ? 0 : b + 2;
    for (size_t p = 0; p < paths; ++p) {
      const size_t count = b == 2 && p == 1 ? 0 : 3 + p + b;
      std::vector<double> pts;
      std::vector<Index> segs;
      for (size_t i = 0; i < count; ++i) {
        for (int k = 0; k < 4; ++k) pts.push_back(x += 0.37);
        segs.push_back(face++);
      }
      const size_t nseg = count ? count - 1 : 0;
      a.append(pts.data(), count, segs.data(), nseg, face);
      whole.append(pts.data(), count, segs.data(), nseg, face);
      ++face;
    }
  }
  ASSERT_EQ(whole.num_paths(), 2u + 4 + 5);
  for (bool zip64 : {false, true}) {
    std::string expect;
    write_paths_npz(
        whole, [&](std::string_view t) { expect.append(t); }, zip64);
    std::string z;
    NpzPathStream s(
        4, [&](std::string_view t) { z.append(t); },
        [&](std::uint64_t at, std::string_view t) {
          ASSERT_LE(at + t.size(), z.size());
          z.replace(size_t(at), t.size(), t);
        },
        zip64);
    for (const PathArrays& a : batches) s.add(a);
    s.finish();
    EXPECT_EQ(z, expect) << "zip64 " << zip64;
    const auto m = read_zip(z);
    EXPECT_EQ(dict_of(m.at("points.npy").header),
              "{'descr': '<f8', 'fortran_order': False, 'shape': (" +
                  std::to_string(whole.num_points()) + ", 4), }");
    EXPECT_EQ(m.at("points.npy").data,
              std::string(bytes(whole.points.data(), whole.points.size() * sizeof(double))));
    EXPECT_EQ(m.at("points.npy").zip64, zip64);
  }
  // Paths of another dimension are refused before anything of them is put.
  std::string z;
  NpzPathStream s(
      3, [&](std::string_view t) { z.append(t); }, [](std::uint64_t, std::string_view) {});
  const size_t before = z.size();
  EXPECT_THROW(s.add(batches[0]), ArgumentError);
  EXPECT_EQ(z.size(), before);
}

// `spacewalk family … -o F.npz` and `--format csv` of the same family: the archive's points,
// index and faces are the CSV's rows (the doubles the text spells, its path column, its face
// column); an existing file is not replaced without --force.
TEST(IoNpz, FamilyArchiveHoldsTheCsvRows) {
  const auto dir = temp_dir();
  const std::string bin = SPACEWALK_BIN;
  const std::string fam = bin +
                          " family torus:R=1,r=0.4,res=60x30 --start 0:1,1,1 --angle 10 "
                          "--fan 40 --length 2 --threads 2 ";
  ASSERT_EQ(run(fam + "-o " + (dir / "f.npz").string()), 0);
  ASSERT_EQ(run(fam + "-o " + (dir / "f.csv").string()), 0);
  EXPECT_NE(run(fam + "-o " + (dir / "f.npz").string() + " 2>/dev/null"), 0);
  // Streamed into the file as it is traced, kept whole on the way to standard output: the
  // same bytes.
  ASSERT_EQ(run(fam + "--format npz > " + (dir / "g.npz").string()), 0);
  EXPECT_EQ(read_file(dir / "f.npz"), read_file(dir / "g.npz"));
  const auto m = read_zip(read_file(dir / "f.npz"));
  std::istringstream csv(read_file(dir / "f.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "path,index,face,x1,x2,x3");
  std::vector<double> pts;
  std::vector<std::int32_t> faces;
  std::vector<std::int64_t> index = {0};
  long long last_path = 0;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 6u);
    const long long p = std::stoll(cells[0]);
    if (p != last_path) index.push_back(std::int64_t(faces.size()));
    last_path = p;
    faces.push_back(std::int32_t(std::stol(cells[2])));
    for (int k = 3; k < 6; ++k) pts.push_back(std::strtod(cells[size_t(k)].c_str(), nullptr));
  }
  index.push_back(std::int64_t(faces.size()));
  EXPECT_EQ(index.size(), 41u);
  EXPECT_EQ(m.at("points.npy").data, std::string(bytes(pts.data(), pts.size() * 8)));
  EXPECT_EQ(m.at("faces.npy").data, std::string(bytes(faces.data(), faces.size() * 4)));
  EXPECT_EQ(m.at("index.npy").data, std::string(bytes(index.data(), index.size() * 8)));
  // One trace of each kind of mesh as an archive too: a surface, a curve, a 3-manifold.
  for (const char* args :
       {"torus --start 0:1,1,1 --angle 20 --length 3", "torus-knot --start 0:0.5 --length 2",
        "s3 --start 0:1,1,1,1 "
        "--direction 1,0,0,0 --length 1"}) {
    const auto out = dir / "t.npz";
    ASSERT_EQ(run(bin + " trace " + args + " -o " + out.string() + " --force"), 0) << args;
    const auto t = read_zip(read_file(out));
    EXPECT_EQ(t.size(), 3u) << args;
    EXPECT_EQ(t.at("index.npy").data.size(), 16u) << args;  // one path: [0, points]
  }
  std::filesystem::remove_all(dir);
}
