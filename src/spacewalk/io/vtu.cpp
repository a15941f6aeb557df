// VTK XML meshes (vtu.hpp): the XML through tinyxml2, raw appended data cut off before
// parsing (it is not text), DataArrays decoded by hand (base64, zlib blocks, byte order).
#include <spacewalk/io/detail/cells.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/detail/vtk_cells.hpp>
#include <spacewalk/io/vtk.hpp>
#include <spacewalk/io/vtu.hpp>

#include <fmt/format.h>
#if !SPACEWALK_NO_TINYXML2
#include <tinyxml2.h>
#include <zlib.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace sw::io {

#if !SPACEWALK_NO_TINYXML2
namespace {

using detail::quote;

/// zlib's largest deflate expansion (about 1032:1): a block that claims to inflate beyond
/// this ratio is corrupt, and is refused before its output is allocated.
constexpr double kMaxInflateRatio = 1032;
/// Largest decoded DataArray (bytes): beyond Index range for any element type.
constexpr double kMaxArrayBytes = double(1ULL << 34);

/// A DataArray's element type.
struct ElemType {
  int size = 4;
  bool is_float = true;
  bool is_signed = true;
};

bool elem_type(std::string_view n, ElemType& t) {
  struct Named {
    const char* name;
    ElemType type;
  };
  static constexpr Named kTypes[] = {
      {"Int8", {1, false, true}},    {"UInt8", {1, false, false}},  {"Int16", {2, false, true}},
      {"UInt16", {2, false, false}}, {"Int32", {4, false, true}},   {"UInt32", {4, false, false}},
      {"Int64", {8, false, true}},   {"UInt64", {8, false, false}}, {"Float32", {4, true, true}},
      {"Float64", {8, true, true}},  {"Char", {1, false, true}},    {"UChar", {1, false, false}},
      {"Short", {2, false, true}},   {"UShort", {2, false, false}}, {"Int", {4, false, true}},
      {"UInt", {4, false, false}},   {"Long", {8, false, true}},    {"ULong", {8, false, false}},
      {"Float", {4, true, true}},    {"Double", {8, true, true}},   {"vtkIdType", {8, false, true}},
  };
  for (const Named& k : kTypes)
    if (n == k.name) return t = k.type, true;
  return false;
}

int base64_value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

/// Bytes of a DataArray: raw (appended raw data) or base64 text, read on in order. Base64 is
/// decoded a quantum at a time with '=' padding allowed inside the text: VTK encodes an
/// array's header and its data as two base64 runs, one after the other.
class ByteSource {
 public:
  ByteSource(std::string_view data, bool base64) : data_(data), base64_(base64) {}

  /// Bytes still available at most (for bounds checks before allocating).
  double available() const {
    const double left = double(data_.size() - std::min(pos_, data_.size()));
    return base64_ ? left * 3 / 4 + double(pending_.size() - taken_) : left;
  }

  /// Append the next n bytes to out. \return false when the data ends first or base64 is
  /// malformed (why() says which)
  bool read(size_t n, std::string& out) {
    if (!base64_) {
      if (data_.size() - std::min(pos_, data_.size()) < n) return why_ = "data ends early", false;
      out.append(data_.data() + pos_, n);
      pos_ += n;
      return true;
    }
    while (n > 0) {
      if (taken_ < pending_.size()) {
        const size_t k = std::min(n, pending_.size() - taken_);
        out.append(pending_, taken_, k);
        taken_ += k;
        n -= k;
        continue;
      }
      if (!quantum()) return false;
    }
    return true;
  }
  const char* why() const { return why_; }

 private:
  /// Decode the next 4 base64 characters (blanks skipped) into pending_.
  bool quantum() {
    pending_.clear();
    taken_ = 0;
    int v[4], got = 0, pad = 0;
    while (got < 4) {
      if (pos_ >= data_.size())
        return why_ = got ? "base64 data ends inside a quantum" : "base64 data ends early", false;
      const unsigned char c = static_cast<unsigned char>(data_[pos_]);
      if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
        ++pos_;
        continue;
      }
      if (c == '=' && got >= 2) {
        ++pad;
        v[got++] = 0;
        ++pos_;
        continue;
      }
      const int b = base64_value(c);
      if (b < 0 || pad) return why_ = "invalid base64 character", false;
      v[got++] = b;
      ++pos_;
    }
    const std::uint32_t w = std::uint32_t(v[0]) << 18 | std::uint32_t(v[1]) << 12 |
                            std::uint32_t(v[2]) << 6 | std::uint32_t(v[3]);
    const char bytes[3] = {char(w >> 16), char((w >> 8) & 0xff), char(w & 0xff)};
    pending_.assign(bytes, 3 - size_t(pad));
    return true;
  }

  std::string_view data_;
  bool base64_;
  size_t pos_ = 0;
  std::string pending_;
  size_t taken_ = 0;
  const char* why_ = "";
};

/// One piece of an unstructured grid or polydata and the arrays read from it.
struct Reader {
  Reader(std::string_view b, const std::string& n) : bytes(b), name(n) {}
  std::string_view bytes;
  const std::string& name;
  bool big_endian = false;
  int header_size = 4;  ///< UInt32 or UInt64 headers
  bool compressed = false;
  std::string_view appended;  ///< after the '_' of AppendedData (raw or base64)
  bool appended_base64 = false;

  [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& msg) const {
    throw ParseError(name, e ? e->GetLineNum() : 0, msg);
  }

  std::uint64_t unsigned_at(const char* p, int size) const {
    std::uint64_t v = 0;
    const auto* u = reinterpret_cast<const unsigned char*>(p);
    for (int i = 0; i < size; ++i) v |= std::uint64_t(u[big_endian ? size - 1 - i : i]) << (8 * i);
    return v;
  }

  double value_at(const char* p, const ElemType& t) const {
    const std::uint64_t u = unsigned_at(p, t.size);
    if (t.is_float) {
      if (t.size == 4) {
        float f;
        const auto u32 = std::uint32_t(u);
        std::memcpy(&f, &u32, 4);
        return f;
      }
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if (!t.is_signed) return double(u);
    switch (t.size) {
      case 1:
        return std::int8_t(u);
      case 2:
        return std::int16_t(u);
      case 4:
        return std::int32_t(u);
      default:
        return double(std::int64_t(u));
    }
  }

  /// The decoded bytes of a binary or appended array (header read, blocks inflated).
  std::string binary_bytes(const tinyxml2::XMLElement* e, ByteSource& src) const {
    std::string h;
    auto need = [&](size_t n, const char* what) {
      if (!src.read(n, h))
        fail(e, fmt::format("DataArray {}: {} ({})", quote(attr(e, "Name")), src.why(), what));
    };
    if (!compressed) {
      need(size_t(header_size), "header");
      const std::uint64_t n = unsigned_at(h.data(), header_size);
      if (double(n) > src.available() || double(n) > kMaxArrayBytes)
        fail(e, fmt::format("DataArray {}: header announces {} bytes, {} remain (truncated?)",
                            quote(attr(e, "Name")), n, std::uint64_t(src.available())));
      std::string out;
      out.reserve(size_t(n));
      if (!src.read(size_t(n), out))
        fail(e, fmt::format("DataArray {}: {}", quote(attr(e, "Name")), src.why()));
      return out;
    }
    need(size_t(header_size), "compression header");
    const std::uint64_t blocks = unsigned_at(h.data(), header_size);
    if (double(blocks) * header_size > src.available())
      fail(e, fmt::format("DataArray {}: {} compressed blocks announced, the data is shorter",
                          quote(attr(e, "Name")), blocks));
    need(size_t(header_size) * size_t(2 + blocks), "compression header");
    const std::uint64_t block_size = unsigned_at(h.data() + header_size, header_size);
    std::uint64_t last_size = unsigned_at(h.data() + 2 * header_size, header_size);
    if (last_size == 0) last_size = block_size;
    if (blocks && last_size > block_size)
      fail(e, fmt::format("DataArray {}: last block of {} bytes exceeds the block size {}",
                          quote(attr(e, "Name")), last_size, block_size));
    double total_in = 0, total_out = 0;
    std::vector<std::uint64_t> sizes(static_cast<size_t>(blocks));
    for (std::uint64_t b = 0; b < blocks; ++b) {
      sizes[size_t(b)] = unsigned_at(h.data() + (3 + b) * header_size, header_size);
      total_in += double(sizes[size_t(b)]);
    }
    if (blocks) total_out = double(block_size) * double(blocks - 1) + double(last_size);
    if (total_in > src.available())
      fail(e, fmt::format("DataArray {}: {} compressed bytes announced, {} remain (truncated?)",
                          quote(attr(e, "Name")), total_in, std::uint64_t(src.available())));
    if (total_out > kMaxArrayBytes || total_out > (total_in + 64) * kMaxInflateRatio)
      fail(e, fmt::format("DataArray {}: {} compressed bytes cannot inflate to {} bytes",
                          quote(attr(e, "Name")), total_in, total_out));
    std::string out(size_t(total_out), '\0');
    size_t at = 0;
    std::string block;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      block.clear();
      if (!src.read(size_t(sizes[size_t(b)]), block))
        fail(e, fmt::format("DataArray {}: block {}: {}", quote(attr(e, "Name")), b, src.why()));
      const size_t want = size_t(b + 1 == blocks ? last_size : block_size);
      uLongf got = uLongf(want);
      const int rc = uncompress(reinterpret_cast<Bytef*>(out.data() + at), &got,
                                reinterpret_cast<const Bytef*>(block.data()), uLong(block.size()));
      if (rc != Z_OK || got != want)
        fail(e, fmt::format("DataArray {}: zlib block {} is corrupt or not {} bytes ({})",
                            quote(attr(e, "Name")), b, want,
                            rc == Z_OK ? "size differs" : zError(rc)));
      at += want;
    }
    return out;
  }

  static std::string attr(const tinyxml2::XMLElement* e, const char* a) {
    const char* v = e ? e->Attribute(a) : nullptr;
    return v ? v : "";
  }

  /// The values of a DataArray (components interleaved), converted to double.
  std::vector<double> values(const tinyxml2::XMLElement* e, long long* components = nullptr) const {
    ElemType t;
    const std::string type = attr(e, "type");
    if (!elem_type(type, t))
      fail(e,
           fmt::format("DataArray {}: unsupported type {}", quote(attr(e, "Name")), quote(type)));
    long long comps = 1;
    if (const char* c = e->Attribute("NumberOfComponents"); c && *c) {
      if (!detail::parse_int(c, comps) || comps < 1 || comps > detail::kMaxDimension)
        fail(e, fmt::format("DataArray {}: NumberOfComponents {} out of range [1, {}]",
                            quote(attr(e, "Name")), quote(c), detail::kMaxDimension));
    }
    if (components) *components = comps;
    const std::string format = attr(e, "format");
    std::vector<double> out;
    if (format == "ascii" || format.empty()) {
      const char* text = e->GetText();
      detail::Scanner sc(text ? std::string_view(text) : std::string_view(), name, 0,
                         e->GetLineNum());
      sc.set_comments(false);
      while (!sc.at_end()) {
        out.push_back(t.is_float ? sc.number("DataArray value")
                                 : double(sc.integer("DataArray value")));
        if (out.size() > size_t(detail::kMaxCount)) sc.fail("too many values");
      }
      return out;
    }
    std::string raw;
    if (format == "binary") {
      const char* text = e->GetText();
      ByteSource src(text ? std::string_view(text) : std::string_view(), true);
      raw = binary_bytes(e, src);
    } else if (format == "appended") {
      long long off = -1;
      const std::string o = attr(e, "offset");
      if (!detail::parse_int(o, off) || off < 0)
        fail(e, fmt::format("DataArray {}: bad offset {}", quote(attr(e, "Name")), quote(o)));
      if (appended.data() == nullptr)
        fail(e, "DataArray format=\"appended\" without an AppendedData section");
      if (size_t(off) > appended.size())
        fail(e, fmt::format("DataArray {}: offset {} beyond the {} bytes of appended data",
                            quote(attr(e, "Name")), off, appended.size()));
      ByteSource src(appended.substr(size_t(off)), appended_base64);
      raw = binary_bytes(e, src);
    } else {
      fail(e,
           fmt::format("DataArray {}: unknown format {}", quote(attr(e, "Name")), quote(format)));
    }
    if (raw.size() % size_t(t.size))
      fail(e, fmt::format("DataArray {}: {} bytes is not a whole number of {}-byte values",
                          quote(attr(e, "Name")), raw.size(), t.size));
    out.resize(raw.size() / size_t(t.size));
    for (size_t i = 0; i < out.size(); ++i) out[i] = value_at(raw.data() + i * size_t(t.size), t);
    if (t.is_float)
      for (double x : out)
        if (!std::isfinite(x))
          fail(e, fmt::format("DataArray {}: a value is not finite", quote(attr(e, "Name"))));
    return out;
  }
};

const tinyxml2::XMLElement* child_array(const tinyxml2::XMLElement* parent, const char* name) {
  for (auto* a = parent->FirstChildElement("DataArray"); a;
       a = a->NextSiblingElement("DataArray")) {
    const char* n = a->Attribute("Name");
    if (n && std::strcmp(n, name) == 0) return a;
  }
  return nullptr;
}

long long count_attr(const Reader& r, const tinyxml2::XMLElement* e, const char* a) {
  const char* v = e->Attribute(a);
  long long n = 0;
  if (!v) return 0;
  if (!detail::parse_int(v, n) || n < 0 || n > detail::kMaxCount)
    r.fail(e, fmt::format("{}={} is not a count in [0, 2^31-1]", a, quote(v)));
  return n;
}

/// Cells of one cell block: connectivity and offsets (end offsets, or with a leading 0).
void add_cells(const Reader& r, const tinyxml2::XMLElement* block, long long n_cells,
               const std::vector<double>* types, int fixed_type, Index base, Index n_points,
               detail::CellCollector& cells) {
  const char* kind = block->Name();
  const auto* conn_e = child_array(block, "connectivity");
  const auto* off_e = child_array(block, "offsets");
  if (!conn_e || !off_e)
    r.fail(block, fmt::format("<{}> needs DataArrays named connectivity and offsets", kind));
  const std::vector<double> conn = r.values(conn_e);
  std::vector<double> off = r.values(off_e);
  if (off.size() == size_t(n_cells) + 1 && !off.empty() && off[0] == 0) off.erase(off.begin());
  if (off.size() != size_t(n_cells))
    r.fail(off_e, fmt::format("<{}>: {} offsets for {} cells", kind, off.size(), n_cells));
  if (types && types->size() != size_t(n_cells))
    r.fail(block, fmt::format("<{}>: {} types for {} cells", kind, types->size(), n_cells));
  std::vector<Index> ids;
  double start = 0;
  for (long long c = 0; c < n_cells; ++c) {
    const double end = off[size_t(c)];
    if (!(end >= start && end <= double(conn.size())) || end != std::floor(end))
      r.fail(off_e, fmt::format("<{}>: offset {} of cell {} is not in order within the {} "
                                "connectivity entries",
                                kind, end, c, conn.size()));
    ids.clear();
    for (size_t i = size_t(start); i < size_t(end); ++i) {
      const double v = conn[i];
      if (!(v >= 0 && v < double(n_points)) || v != std::floor(v))
        r.fail(conn_e, fmt::format("<{}>: cell {} has point index {} out of range [0, {})", kind, c,
                                   v, n_points));
      ids.push_back(Index(v) + base);
    }
    int type = fixed_type;
    if (types) {
      const double t = (*types)[size_t(c)];
      if (!(t >= 0 && t <= 255) || t != std::floor(t))
        r.fail(block, fmt::format("<{}>: cell {} has cell type {}", kind, c, t));
      type = int(t);
    }
    const std::string problem =
        detail::add_vtk_cell(type, ids.data(), (long long)ids.size(), cells, block->GetLineNum());
    if (!problem.empty()) r.fail(block, fmt::format("<{}>: cell {}: {}", kind, c, problem));
    start = end;
  }
}

}  // namespace
#endif

bool looks_like_vtk_xml(std::string_view b) {
  if (b.substr(0, 3) == "\xEF\xBB\xBF") b.remove_prefix(3);
  const size_t p = b.find_first_not_of(" \t\r\n");
  if (p == std::string_view::npos) return false;
  b.remove_prefix(p);
  return b.substr(0, 5) == "<?xml" || b.substr(0, 8) == "<VTKFile";
}

#if SPACEWALK_NO_TINYXML2
// A build without tinyxml2 and zlib (the web page): the file is named, not misread.
MeshData read_vtu(std::string_view, const std::string& name, const ReadOptions&) {
  throw ParseError(name, 1,
                   "VTK XML (.vtu, .vtp) is not read in this build (no tinyxml2): save it as "
                   "legacy VTK (.vtk) or convert it with `spacewalk convert`");
}
#else
MeshData read_vtu(std::string_view bytes, const std::string& name, const ReadOptions& opts) {
  Reader r(bytes, name);
  // Appended data is not XML text (raw bytes may hold '<' and '&'): parse the XML up to its
  // start tag, closed by hand, and keep the bytes after its '_' marker.
  std::string xml(bytes);
  const size_t tag = bytes.find("<AppendedData");
  if (tag != std::string_view::npos) {
    const size_t gt = bytes.find('>', tag);
    if (gt == std::string_view::npos)
      throw ParseError(name, 1 + long(std::count(bytes.begin(), bytes.begin() + long(tag), '\n')),
                       "unterminated <AppendedData> tag");
    const size_t mark = bytes.find_first_not_of(" \t\r\n", gt + 1);
    if (mark != std::string_view::npos && bytes[mark] == '_') {
      r.appended = bytes.substr(mark + 1);
      xml = std::string(bytes.substr(0, gt + 1)) + "</AppendedData></VTKFile>";
    }
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    std::string why = doc.ErrorStr();
    if (const size_t c = why.find(": ", why.find("Line number=")); c != std::string::npos)
      why = why.substr(c + 2);
    throw ParseError(name, doc.ErrorLineNum(),
                     fmt::format("malformed XML: {} ({})", doc.ErrorName(), why));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "VTKFile") != 0)
    r.fail(root, "XML without a <VTKFile> root: not a VTK XML file");
  const std::string type = Reader::attr(root, "type");
  if (type != "UnstructuredGrid" && type != "PolyData")
    r.fail(root, fmt::format("VTKFile type {} is not read (spacewalk reads UnstructuredGrid "
                             ".vtu and PolyData .vtp meshes)",
                             quote(type)));
  const std::string order = Reader::attr(root, "byte_order");
  if (!order.empty() && order != "LittleEndian" && order != "BigEndian")
    r.fail(root, "byte_order " + quote(order) + " (expected LittleEndian or BigEndian)");
  r.big_endian = order == "BigEndian";
  const std::string header = Reader::attr(root, "header_type");
  if (!header.empty() && header != "UInt32" && header != "UInt64")
    r.fail(root, "header_type " + quote(header) + " (expected UInt32 or UInt64)");
  r.header_size = header == "UInt64" ? 8 : 4;
  const std::string compressor = Reader::attr(root, "compressor");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    r.fail(root,
           "compressor " + quote(compressor) + " is not read (save with zlib compression or none)");
  r.compressed = !compressor.empty();
  if (const auto* app = root->FirstChildElement("AppendedData")) {
    const std::string enc = Reader::attr(app, "encoding");
    if (enc != "raw" && enc != "base64")
      r.fail(app, "AppendedData encoding " + quote(enc) + " (expected raw or base64)");
    r.appended_base64 = enc == "base64";
    if (!r.appended.data()) r.fail(app, "AppendedData without its '_' marker");
  }
  const bool grid = type == "UnstructuredGrid";
  const tinyxml2::XMLElement* g = root->FirstChildElement(type.c_str());
  if (!g) r.fail(root, fmt::format("VTKFile without its <{}> element", type));
  MeshData m;
  m.name = name;
  m.N = 0;
  detail::CellCollector cells;
  std::vector<double> positions;  // 3 per point
  std::vector<double> coords;     // N per point, from kVtkCoordinatesArray
  long long coord_n = 0;
  bool all_have_coords = true;
  Index total_points = 0;
  int pieces = 0;
  for (auto* piece = g->FirstChildElement("Piece"); piece;
       piece = piece->NextSiblingElement("Piece")) {
    ++pieces;
    const long long np = count_attr(r, piece, "NumberOfPoints");
    if (np > detail::kMaxCount - total_points) r.fail(piece, "more than 2^31-1 points");
    const auto* pts = piece->FirstChildElement("Points");
    const auto* pa = pts ? pts->FirstChildElement("DataArray") : nullptr;
    if (np > 0 && !pa) r.fail(piece, "<Piece> without <Points><DataArray>");
    if (pa) {
      long long comps = 0;
      std::vector<double> p = r.values(pa, &comps);
      if (comps != 3)
        r.fail(pa, fmt::format("Points have {} components (VTK points have 3)", comps));
      if (p.size() != size_t(np) * 3)
        r.fail(pa, fmt::format("Points hold {} values, NumberOfPoints={} needs {}", p.size(), np,
                               3 * np));
      positions.insert(positions.end(), p.begin(), p.end());
    }
    const auto* pd = piece->FirstChildElement("PointData");
    const auto* ca = pd ? child_array(pd, std::string(kVtkCoordinatesArray).c_str()) : nullptr;
    if (ca) {
      long long comps = 0;
      std::vector<double> c = r.values(ca, &comps);
      if (coord_n && comps != coord_n)
        r.fail(ca, fmt::format("{} has {} components here, {} in an earlier piece",
                               kVtkCoordinatesArray, comps, coord_n));
      coord_n = comps;
      if (c.size() != size_t(np) * size_t(comps))
        r.fail(ca, fmt::format("{} holds {} values, {} points of {} need {}", kVtkCoordinatesArray,
                               c.size(), np, comps, np * comps));
      coords.insert(coords.end(), c.begin(), c.end());
    } else if (np > 0) {
      all_have_coords = false;
    }
    if (grid) {
      const long long nc = count_attr(r, piece, "NumberOfCells");
      const auto* ce = piece->FirstChildElement("Cells");
      if (nc > 0 && !ce) r.fail(piece, "<Piece> without <Cells>");
      if (ce) {
        const auto* te = child_array(ce, "types");
        if (!te) r.fail(ce, "<Cells> needs a DataArray named types");
        const std::vector<double> types = r.values(te);
        add_cells(r, ce, nc, &types, -1, total_points, Index(np), cells);
      }
    } else {
      static constexpr std::pair<const char*, const char*> kBlocks[] = {
          {"Verts", "NumberOfVerts"},
          {"Lines", "NumberOfLines"},
          {"Strips", "NumberOfStrips"},
          {"Polys", "NumberOfPolys"}};
      static constexpr int kTypes[] = {detail::kVtkPolyVertex, detail::kVtkPolyLine,
                                       detail::kVtkTriangleStrip, detail::kVtkPolygon};
      for (int b = 0; b < 4; ++b) {
        const long long nc = count_attr(r, piece, kBlocks[b].second);
        const auto* be = piece->FirstChildElement(kBlocks[b].first);
        if (nc > 0 && !be)
          r.fail(piece, fmt::format("{}={} without <{}>", kBlocks[b].second, nc, kBlocks[b].first));
        if (be && nc > 0) add_cells(r, be, nc, nullptr, kTypes[b], total_points, Index(np), cells);
      }
    }
    total_points += Index(np);
  }
  if (!pieces) r.fail(g, fmt::format("<{}> without a <Piece>", type));
  if (coord_n && !all_have_coords)
    r.fail(g, fmt::format("{} is missing in some pieces", kVtkCoordinatesArray));
  if (coord_n) {
    m.N = int(coord_n);
    m.positions = std::move(coords);
  } else {
    m.N = 3;
    m.positions = std::move(positions);
  }
  std::move(cells).finish(m, name, opts, g->GetLineNum());
  return m;
}
#endif

}  // namespace sw::io
