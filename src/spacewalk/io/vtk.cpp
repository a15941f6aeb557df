// VTK legacy meshes (vtk.hpp): a keyword-driven reader over the text, with binary blocks
// read in place after their keyword line, and the 4.2 writer.
#include <spacewalk/io/detail/cells.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/detail/vtk_cells.hpp>
#include <spacewalk/io/vtk.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>

namespace sw::io {

namespace {

using detail::quote;
using detail::Scanner;

/// The coordinates array may differ from POINTS by float rounding (POINTS written as float).
constexpr double kPointsAgreeRelative = 1e-6;

std::string lower(std::string_view s) {
  std::string r(s);
  std::transform(r.begin(), r.end(), r.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return r;
}

/// A VTK data type: bytes per value in BINARY files and how to decode them.
struct DataType {
  int size = 4;
  bool is_float = true;
  bool is_signed = true;
};

std::optional<DataType> data_type(std::string_view name) {
  const std::string n = lower(name);
  if (n == "unsigned_char") return DataType{1, false, false};
  if (n == "char" || n == "signed_char") return DataType{1, false, true};
  if (n == "unsigned_short") return DataType{2, false, false};
  if (n == "short") return DataType{2, false, true};
  if (n == "unsigned_int") return DataType{4, false, false};
  if (n == "int") return DataType{4, false, true};
  if (n == "unsigned_long" || n == "vtktypeuint64") return DataType{8, false, false};
  if (n == "long" || n == "vtktypeint64" || n == "vtkidtype") return DataType{8, false, true};
  if (n == "float") return DataType{4, true, true};
  if (n == "double") return DataType{8, true, true};
  return std::nullopt;
}

/// One cell array: ids of cell c are conn[offsets[c] .. offsets[c+1]); the VTK type of every
/// cell is `type` (POLYDATA sections) or types[c] (UNSTRUCTURED_GRID).
struct CellArray {
  std::vector<double> offsets{0};
  std::vector<double> conn;
  int type = -1;
  long line = 0;
  std::string what;
};

class LegacyReader {
 public:
  LegacyReader(std::string_view bytes, const std::string& name) : bytes_(bytes), sc_(bytes, name) {
    sc_.set_comments(false);
  }

  MeshData read(const ReadOptions& opts);

 private:
  [[noreturn]] void fail(const std::string& msg) const { sc_.fail(msg); }
  [[noreturn]] void fail_at(long line, const std::string& msg) const { sc_.fail_at(line, msg); }
  const std::string& name() const { return sc_.file(); }

  void header();
  std::string keyword(std::string_view what) { return lower(sc_.next(what)); }
  long long count(std::string_view what) {
    const long long n = sc_.integer(std::string(what) + " count");
    sc_.check_count(n, what, 0, sc_.line());
    return n;
  }
  DataType type(std::string_view what) {
    const auto t = sc_.next(what);
    const auto d = data_type(t);
    if (!d)
      fail("unsupported data type " + quote(t) + " for " + std::string(what) +
           " (bit and string arrays are not read)");
    return *d;
  }
  /// Read `n` values of type t (or skip them when out is null), text or binary.
  void values(long long n, const DataType& t, std::vector<double>* out, std::string_view what,
              long line);
  /// The cell array of a CELLS / LINES / POLYGONS ... keyword (both layouts).
  CellArray cells(std::string_view what, int cell_type);
  /// Skip an attribute of POINT_DATA / CELL_DATA with `n` tuples, or keep the coordinates
  /// array when it is one.
  void attribute(const std::string& kw, long long n, bool point_data);
  void field(long long n_default, bool point_data);
  void metadata();
  /// The coordinates array, when a point attribute has its name.
  void maybe_coordinates(std::string_view array, bool point_data, long long comps,
                         std::vector<double>& data, long line);

  std::string_view bytes_;
  Scanner sc_;
  bool binary_ = false;
  int major_ = 4;
  std::string dataset_;
  long dataset_line_ = 0;
  std::vector<double> points_;
  long long num_points_ = -1;
  long points_line_ = 0;
  std::vector<CellArray> cell_arrays_;
  std::vector<double> cell_types_;
  long types_line_ = 0;
  std::vector<double> coords_;
  long long coord_comps_ = 0;
  long coords_line_ = 0;
};

void LegacyReader::header() {
  // Line 1: "# vtk DataFile Version x.y", line 2: a title, line 3: ASCII or BINARY.
  auto line_at = [&](size_t& p) {
    const size_t e = bytes_.find('\n', p);
    std::string_view l = bytes_.substr(p, e == std::string_view::npos ? bytes_.size() - p : e - p);
    p = e == std::string_view::npos ? bytes_.size() : e + 1;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
  };
  size_t p = 0;
  const std::string_view first = line_at(p);
  const std::string_view version = first.substr(std::min<size_t>(first.size(), 22));
  const size_t digits = version.find_first_of("0123456789");
  if (digits == std::string_view::npos) sc_.fail_at(1, "VTK header without a version number");
  major_ = version[digits] - '0';
  if (p >= bytes_.size()) sc_.fail_at(1, "VTK file ends after the header line (no title)");
  line_at(p);
  if (p >= bytes_.size())
    sc_.fail_at(2, "VTK file ends after the title (expected ASCII or BINARY)");
  std::string mode = lower(line_at(p));
  while (!mode.empty() && std::isspace(static_cast<unsigned char>(mode.back()))) mode.pop_back();
  while (!mode.empty() && std::isspace(static_cast<unsigned char>(mode.front())))
    mode.erase(mode.begin());
  if (mode != "ascii" && mode != "binary")
    sc_.fail_at(3, "expected ASCII or BINARY, got " + quote(mode));
  binary_ = mode == "binary";
  sc_.set_pos(p, 4);
}

void LegacyReader::values(long long n, const DataType& t, std::vector<double>* out,
                          std::string_view what, long line) {
  if (n < 0 || n > detail::kMaxCount)
    fail_at(line, fmt::format("{}: {} values is out of range", what, n));
  if (!binary_) {
    sc_.check_count(n, std::string(what) + " value", 2.0, line);
    if (out) {
      out->reserve(out->size() + size_t(n));
      for (long long i = 0; i < n; ++i) out->push_back(sc_.number(what));
    } else {
      for (long long i = 0; i < n; ++i) sc_.next(what);
    }
    return;
  }
  sc_.begin_binary(what);
  const size_t start = sc_.pos();
  const double need = double(n) * t.size;
  if (need > double(sc_.remaining()))
    fail_at(line, fmt::format("{}: binary data needs {} bytes, only {} remain (truncated file?)",
                              what, need, sc_.remaining()));
  const size_t bytes = size_t(n) * size_t(t.size);
  if (out) {
    detail::BinReader br(bytes_, start, true, name(), line);
    out->reserve(out->size() + size_t(n));
    for (long long i = 0; i < n; ++i)
      out->push_back(br.scalar(t.size, t.is_float, t.is_signed, what));
  }
  sc_.skip_bytes(bytes);
}

CellArray LegacyReader::cells(std::string_view what, int cell_type) {
  CellArray a;
  a.type = cell_type;
  a.line = sc_.line();
  a.what = std::string(what);
  const long long first = count(std::string(what) + " cell");
  const long long second = count(std::string(what) + " size");
  if (major_ >= 5) {
    // 5.1: CELLS n_offsets n_connectivity, then OFFSETS type ..., CONNECTIVITY type ...
    if (keyword("OFFSETS") != "offsets") fail("expected OFFSETS after " + std::string(what));
    DataType t = type("OFFSETS");
    a.offsets.clear();
    values(first, t, &a.offsets, "OFFSETS", sc_.line());
    if (keyword("CONNECTIVITY") != "connectivity") fail("expected CONNECTIVITY after OFFSETS");
    t = type("CONNECTIVITY");
    values(second, t, &a.conn, "CONNECTIVITY", sc_.line());
    if (a.offsets.empty()) a.offsets.push_back(0);
    for (size_t c = 0; c < a.offsets.size(); ++c) {
      const double o = a.offsets[c];
      if (!(o >= 0 && o <= double(a.conn.size())) || o != std::floor(o) ||
          (c && o < a.offsets[c - 1]) || (c == 0 && o != 0))
        fail_at(a.line, fmt::format("{}: offset {} of cell {} is not in order within the {} "
                                    "connectivity entries",
                                    what, o, c, a.conn.size()));
    }
    if (a.offsets.back() != double(a.conn.size()))
      fail_at(a.line, fmt::format("{}: the offsets end at {}, the connectivity has {} entries",
                                  what, a.offsets.back(), a.conn.size()));
    return a;
  }
  // Up to 4.2: n cells, `size` integers, each cell its point count then its ids.
  std::vector<double> raw;
  values(second, DataType{4, false, true}, &raw, what, a.line);
  size_t p = 0;
  a.offsets.reserve(size_t(first) + 1);
  for (long long c = 0; c < first; ++c) {
    if (p >= raw.size())
      fail_at(a.line, fmt::format("{}: {} cells announced, the {} integers end after {}", what,
                                  first, raw.size(), c));
    const double k = raw[p++];
    if (!(k >= 0) || k != std::floor(k) || k > double(raw.size() - p))
      fail_at(a.line, fmt::format("{}: cell {} announces {} points, only {} integers remain", what,
                                  c, k, raw.size() - p));
    a.conn.insert(a.conn.end(), raw.begin() + long(p), raw.begin() + long(p + size_t(k)));
    p += size_t(k);
    a.offsets.push_back(double(a.conn.size()));
  }
  if (p != raw.size())
    fail_at(a.line, fmt::format("{}: {} cells use {} of the {} integers announced", what, first, p,
                                raw.size()));
  return a;
}

void LegacyReader::maybe_coordinates(std::string_view array, bool point_data, long long comps,
                                     std::vector<double>& data, long line) {
  if (!point_data || array != kVtkCoordinatesArray) return;
  if (comps < 1 || comps > detail::kMaxDimension)
    fail_at(line, fmt::format("{} has {} components; a point has 1 to {} coordinates",
                              kVtkCoordinatesArray, comps, detail::kMaxDimension));
  if (coord_comps_) fail_at(line, fmt::format("{} given twice", kVtkCoordinatesArray));
  coords_ = std::move(data);
  coord_comps_ = comps;
  coords_line_ = line;
}

void LegacyReader::field(long long n_default, bool point_data) {
  sc_.next("field name");
  const long long arrays = count("field array");
  for (long long a = 0; a < arrays; ++a) {
    const long line = sc_.line();
    const std::string_view array = sc_.next("field array name");
    if (lower(array) == "null_array") continue;
    const long long comps = count("component");
    const long long tuples = count("tuple");
    if (comps > detail::kMaxCount / std::max(1LL, tuples))
      fail(fmt::format("array {}: {} x {} values is too many", quote(array), comps, tuples));
    const DataType t = type("field array");
    const bool keep = point_data && array == kVtkCoordinatesArray;
    std::vector<double> data;
    values(comps * tuples, t, keep ? &data : nullptr, array, line);
    if (keep && n_default >= 0 && tuples != n_default)
      fail_at(line, fmt::format("{} has {} tuples, POINT_DATA says {}", kVtkCoordinatesArray,
                                tuples, n_default));
    maybe_coordinates(array, point_data, comps, data, line);
    if (!sc_.at_end() && lower(sc_.peek()) == "metadata") {
      sc_.next("METADATA");
      metadata();
    }
  }
}

void LegacyReader::metadata() {
  // METADATA blocks (file version 5) run to the next blank line.
  sc_.skip_line();
  while (sc_.remaining()) {
    const size_t p = sc_.pos();
    const size_t e = bytes_.find('\n', p);
    const std::string_view l = bytes_.substr(p, e == std::string_view::npos ? bytes_.npos : e - p);
    sc_.skip_line();
    if (l.find_first_not_of(" \t\r") == std::string_view::npos) return;
  }
}

void LegacyReader::attribute(const std::string& kw, long long n, bool point_data) {
  const long line = sc_.line();
  if (kw == "field") return field(n, point_data);
  if (kw == "metadata") return metadata();
  if (kw == "lookup_table") {  // a table of RGBA entries: floats, or bytes in BINARY files
    sc_.next("table name");
    const long long size = count("lookup table entry");
    if (size > detail::kMaxCount / 4) fail("lookup table too large");
    return values(4 * size, binary_ ? DataType{1, false, false} : DataType{}, nullptr,
                  "LOOKUP_TABLE", line);
  }
  const std::string_view array = sc_.next("attribute name");
  long long comps = 1;
  DataType t;
  if (kw == "scalars") {
    t = type("SCALARS");
    if (sc_.token_on_line()) {
      comps = sc_.integer("SCALARS component count");
      if (comps < 1 || comps > 4) fail(fmt::format("SCALARS with {} components (1..4)", comps));
    }
    const size_t p = sc_.pos();
    const long l = sc_.line();
    if (!sc_.at_end() && lower(sc_.peek()) == "lookup_table") {
      sc_.next("LOOKUP_TABLE");
      sc_.next("table name");
    } else {
      sc_.set_pos(p, l);
    }
  } else if (kw == "color_scalars") {
    comps = sc_.integer("COLOR_SCALARS component count");
    if (comps < 1 || comps > 4) fail(fmt::format("COLOR_SCALARS with {} components (1..4)", comps));
    t = binary_ ? DataType{1, false, false} : DataType{};
  } else if (kw == "vectors" || kw == "normals") {
    comps = 3;
    t = type(kw);
  } else if (kw == "texture_coordinates") {
    comps = sc_.integer("texture coordinate dimension");
    if (comps < 1 || comps > 3) fail(fmt::format("TEXTURE_COORDINATES of dimension {}", comps));
    t = type(kw);
  } else if (kw == "tensors" || kw == "tensors6") {
    comps = kw == "tensors" ? 9 : 6;
    t = type(kw);
  } else if (kw == "global_ids" || kw == "pedigree_ids") {
    t = type(kw);
  } else {
    fail("unknown VTK keyword " + quote(kw) + " in " + (point_data ? "POINT_DATA" : "CELL_DATA"));
  }
  const bool keep = point_data && array == kVtkCoordinatesArray;
  std::vector<double> data;
  values(comps * n, t, keep ? &data : nullptr, array, line);
  maybe_coordinates(array, point_data, comps, data, line);
}

MeshData LegacyReader::read(const ReadOptions& opts) {
  header();
  if (keyword("DATASET") != "dataset") fail("expected DATASET (UNSTRUCTURED_GRID or POLYDATA)");
  dataset_line_ = sc_.line();
  dataset_ = lower(sc_.next("dataset type"));
  if (dataset_ == "structured_points")
    fail("DATASET STRUCTURED_POINTS is a scalar field, not a mesh: open it as field:" + name());
  if (dataset_ != "unstructured_grid" && dataset_ != "polydata")
    fail("DATASET " + quote(dataset_) +
         " is not read (spacewalk reads UNSTRUCTURED_GRID and POLYDATA meshes)");
  const bool grid = dataset_ == "unstructured_grid";
  long long section_n = -1;  // tuples of the current POINT_DATA / CELL_DATA
  int section = 0;           // 0 none, 1 point data, 2 cell data
  while (!sc_.at_end()) {
    const std::string kw = keyword("keyword");
    const long line = sc_.line();
    if (kw == "points") {
      if (num_points_ >= 0) fail("second POINTS section");
      num_points_ = count("point");
      points_line_ = line;
      const DataType t = type("POINTS");
      if (num_points_ > detail::kMaxCount / 3) fail("too many points");
      values(3 * num_points_, t, &points_, "POINTS", line);
      section = 0;
    } else if (grid && kw == "cells") {
      if (!cell_arrays_.empty()) fail("second CELLS section");
      cell_arrays_.push_back(cells("CELLS", -1));
      section = 0;
    } else if (grid && kw == "cell_types") {
      if (types_line_) fail("second CELL_TYPES section");
      types_line_ = line;
      const long long n = count("cell type");
      values(n, DataType{4, false, true}, &cell_types_, "CELL_TYPES", line);
      section = 0;
    } else if (!grid &&
               (kw == "vertices" || kw == "lines" || kw == "polygons" || kw == "triangle_strips")) {
      const int type = kw == "vertices"   ? detail::kVtkPolyVertex
                       : kw == "lines"    ? detail::kVtkPolyLine
                       : kw == "polygons" ? detail::kVtkPolygon
                                          : detail::kVtkTriangleStrip;
      std::string upper = kw;
      for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
      cell_arrays_.push_back(cells(upper, type));
      section = 0;
    } else if (kw == "point_data" || kw == "cell_data") {
      section_n = count(kw == "point_data" ? "POINT_DATA" : "CELL_DATA");
      section = kw == "point_data" ? 1 : 2;
      if (section == 1 && num_points_ >= 0 && section_n != num_points_)
        fail(fmt::format("POINT_DATA {} differs from the {} points", section_n, num_points_));
    } else if (kw == "field" && section == 0) {
      field(-1, false);
    } else if (kw == "metadata") {
      metadata();
    } else if (section) {
      attribute(kw, section_n, section == 1);
    } else {
      fail("unknown VTK keyword " + quote(kw) + " in DATASET " +
           (grid ? "UNSTRUCTURED_GRID" : "POLYDATA"));
    }
  }
  if (num_points_ < 0) fail_at(dataset_line_, "no POINTS section");
  MeshData m;
  m.name = name();
  m.N = 3;
  m.positions = std::move(points_);
  for (double x : m.positions)
    if (!std::isfinite(x)) fail_at(points_line_, "POINTS: a coordinate is not finite");
  if (coord_comps_) {
    if (coords_.size() != size_t(coord_comps_) * size_t(num_points_))
      fail_at(coords_line_, fmt::format("{} has {} values, {} points of {} coordinates need {}",
                                        kVtkCoordinatesArray, coords_.size(), num_points_,
                                        coord_comps_, coord_comps_ * num_points_));
    for (double x : coords_)
      if (!std::isfinite(x))
        fail_at(coords_line_, fmt::format("{}: a coordinate is not finite", kVtkCoordinatesArray));
    const long long n = coord_comps_;
    for (long long v = 0; v < num_points_; ++v)
      for (long long i = 0; i < std::min(n, 3LL); ++i) {
        const double a = coords_[size_t(v * n + i)], b = m.positions[size_t(v * 3 + i)];
        if (std::abs(a - b) > kPointsAgreeRelative * std::max({1.0, std::abs(a), std::abs(b)}) &&
            opts.warnings) {
          opts.warnings->push_back(
              fmt::format("{}:{}: POINTS differ from the first coordinates of {} (point {}); "
                          "the positions are read from {}",
                          name(), coords_line_, kVtkCoordinatesArray, v, kVtkCoordinatesArray));
          v = num_points_;
          break;
        }
      }
    m.N = int(n);
    m.positions = std::move(coords_);
  }
  if (grid) {
    if (cell_arrays_.empty()) fail_at(dataset_line_, "no CELLS section");
    if (!types_line_) fail_at(cell_arrays_[0].line, "CELLS without CELL_TYPES");
    if (cell_types_.size() + 1 != cell_arrays_[0].offsets.size())
      fail_at(types_line_, fmt::format("CELL_TYPES has {} entries for {} cells", cell_types_.size(),
                                       cell_arrays_[0].offsets.size() - 1));
  }
  detail::CellCollector collector;
  std::vector<Index> ids;
  for (const CellArray& a : cell_arrays_) {
    const size_t n_cells = a.offsets.size() - 1;
    for (size_t c = 0; c < n_cells; ++c) {
      int type = a.type;
      if (type < 0) {
        const double t = cell_types_[c];
        if (!(t >= 0 && t <= 255) || t != std::floor(t))
          fail_at(types_line_, fmt::format("cell {} has cell type {}", c, t));
        type = int(t);
      }
      ids.clear();
      for (size_t i = size_t(a.offsets[c]); i < size_t(a.offsets[c + 1]); ++i) {
        const double v = a.conn[i];
        if (!(v >= 0 && v < double(num_points_)) || v != std::floor(v))
          fail_at(a.line, fmt::format("{}: cell {} has point index {} out of range [0, {})", a.what,
                                      c, v, num_points_));
        ids.push_back(Index(v));
      }
      const std::string problem =
          detail::add_vtk_cell(type, ids.data(), (long long)ids.size(), collector, a.line);
      if (!problem.empty()) fail_at(a.line, fmt::format("{}: cell {}: {}", a.what, c, problem));
    }
  }
  std::move(collector).finish(m, name(), opts, dataset_line_);
  return m;
}

}  // namespace

bool looks_like_vtk_legacy(std::string_view bytes) {
  return bytes.size() >= 22 && lower(bytes.substr(0, 22)) == "# vtk datafile version";
}

MeshData read_vtk(std::string_view bytes, const std::string& name, const ReadOptions& opts) {
  LegacyReader r(bytes, name);
  return r.read(opts);
}

namespace {

void put_be(std::string& out, std::uint64_t u, int size) {
  for (int i = size - 1; i >= 0; --i) out.push_back(char((u >> (8 * i)) & 0xff));
}

}  // namespace

std::string write_vtk(const MeshData& m, bool binary) {
  detail::check_mesh_for_writing(m);
  if (m.K < 1) throw IoError("VTK output needs K >= 1 (lines, triangles or tetrahedra)");
  static const char* kNames[] = {"", "segments", "triangles", "tetrahedra"};
  static const int kTypes[] = {0, detail::kVtkLine, detail::kVtkTriangle, detail::kVtkTetra};
  const Index nv = m.num_vertices(), ns = m.num_simplices();
  const int k1 = m.K + 1;
  std::string out = "# vtk DataFile Version 4.2\n";
  out += fmt::format("spacewalk: {} {} in R^{}\n", ns, kNames[m.K], m.N);
  out += binary ? "BINARY\n" : "ASCII\n";
  out += "DATASET UNSTRUCTURED_GRID\n";
  out += fmt::format("POINTS {} double\n", nv);
  auto number = [&](double x, char sep) {
    if (binary) {
      put_be(out, detail::bit_cast<std::uint64_t>(x), 8);
    } else {
      detail::append_double(out, x);
      out += sep;
    }
  };
  auto integer = [&](long long x, char sep) {
    if (binary) {
      put_be(out, std::uint32_t(std::int32_t(x)), 4);
    } else {
      detail::append_int(out, x);
      out += sep;
    }
  };
  for (Index v = 0; v < nv; ++v)
    for (int i = 0; i < 3; ++i)
      number(i < m.N ? m.positions[size_t(v) * m.N + i] : 0.0, i == 2 ? '\n' : ' ');
  if (binary) out += '\n';
  out += fmt::format("CELLS {} {}\n", ns, (long long)ns * (k1 + 1));
  for (Index s = 0; s < ns; ++s) {
    integer(k1, ' ');
    for (int i = 0; i < k1; ++i) integer(m.simplices[size_t(s) * k1 + i], i + 1 == k1 ? '\n' : ' ');
  }
  if (binary) out += '\n';
  out += fmt::format("CELL_TYPES {}\n", ns);
  for (Index s = 0; s < ns; ++s) integer(kTypes[m.K], '\n');
  if (binary) out += '\n';
  if (m.N != 3) {
    out += fmt::format("POINT_DATA {}\nFIELD FieldData 1\n{} {} {} double\n", nv,
                       kVtkCoordinatesArray, m.N, nv);
    for (Index v = 0; v < nv; ++v)
      for (int i = 0; i < m.N; ++i)
        number(m.positions[size_t(v) * m.N + i], i + 1 == m.N ? '\n' : ' ');
    if (binary) out += '\n';
  }
  return out;
}

}  // namespace sw::io
