#include <spacewalk/core/memory.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/ply.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace sw::io {
namespace {

using detail::BinReader;
using detail::quote;
using detail::Scanner;

struct Type {
  int size = 0;
  bool is_float = false, is_signed = false;
};

std::optional<Type> parse_type(std::string_view t) {
  if (t == "char" || t == "int8") return Type{1, false, true};
  if (t == "uchar" || t == "uint8") return Type{1, false, false};
  if (t == "short" || t == "int16") return Type{2, false, true};
  if (t == "ushort" || t == "uint16") return Type{2, false, false};
  if (t == "int" || t == "int32") return Type{4, false, true};
  if (t == "uint" || t == "uint32") return Type{4, false, false};
  if (t == "float" || t == "float32") return Type{4, true, true};
  if (t == "double" || t == "float64") return Type{8, true, true};
  return std::nullopt;
}

/// A vertex index as read, for messages: any double (huge, fractional, not a number) is
/// printed as it is; converting it to an integer first would be undefined behaviour.
std::string index_text(double x) {
  return fmt::format("{}", x);
}

struct Property {
  std::string name;
  Type type;
  bool is_list = false;
  Type count_type;
};

struct Element {
  std::string name;
  long long count = 0;
  long line = 0;
  std::vector<Property> props;
};

/// Coordinate slot of a vertex property name: x y z w x4 x5 ...; -1 otherwise.
int coord_slot(std::string_view n) {
  if (n == "x") return 0;
  if (n == "y") return 1;
  if (n == "z") return 2;
  if (n == "w") return 3;
  if (n.size() >= 2 && n[0] == 'x') {
    long long i;
    if (detail::parse_int(n.substr(1), i) && i >= 4 && i < detail::kMaxDimension) return int(i);
  }
  return -1;
}

int color_slot(std::string_view n) {
  if (n == "red" || n == "r") return 0;
  if (n == "green" || n == "g") return 1;
  if (n == "blue" || n == "b") return 2;
  if (n == "alpha" || n == "a") return 3;
  return -1;
}

/// Value source over either ascii tokens or binary data.
class Source {
 public:
  Source(Scanner* sc, BinReader* br) : sc_(sc), br_(br) {}
  double get(const Type& t, const char* what) {
    if (br_) {
      double v = br_->scalar(t.size, t.is_float, t.is_signed, what);
      if (!std::isfinite(v)) br_->fail(std::string("non-finite ") + what);
      return v;
    }
    if (t.is_float) return sc_->number(what);
    return double(sc_->integer(what));
  }
  [[noreturn]] void fail(const std::string& msg) const {
    if (br_) br_->fail(msg);
    sc_->fail(msg);
  }

 private:
  Scanner* sc_;
  BinReader* br_;
};

}  // namespace

MeshData read_ply(std::string_view data, const std::string& name, const ReadOptions& opts) {
  // Header: line oriented text up to end_header.
  Scanner hs(data, name);
  hs.set_comments(false);
  auto magic = hs.next("ply");
  if (magic != "ply") hs.fail("not a PLY file (first line is not 'ply')");
  hs.skip_line();
  enum { ASCII, LE, BE } fmt = ASCII;
  bool have_format = false;
  std::vector<Element> elems;
  for (;;) {
    auto kw = hs.next("end_header");
    if (kw == "format") {
      auto f = hs.next("format name");
      if (f == "ascii")
        fmt = ASCII;
      else if (f == "binary_little_endian")
        fmt = LE;
      else if (f == "binary_big_endian")
        fmt = BE;
      else
        hs.fail("unknown PLY format " + quote(f));
      auto ver = hs.next("format version");
      if (ver != "1.0" && ver != "1") hs.fail("unsupported PLY version " + quote(ver));
      have_format = true;
    } else if (kw == "comment" || kw == "obj_info") {
    } else if (kw == "element") {
      Element e;
      e.name = std::string(hs.next("element name"));
      e.line = hs.line();
      long long c = hs.integer("element count");
      if (c < 0 || c > detail::kMaxCount)
        hs.fail("element " + quote(e.name) + " count " + std::to_string(c) + " out of range");
      e.count = c;
      elems.push_back(std::move(e));
    } else if (kw == "property") {
      if (elems.empty()) hs.fail("property before any element");
      Property p;
      auto t = hs.next("property type");
      if (t == "list") {
        p.is_list = true;
        auto ct = hs.next("list count type");
        auto c = parse_type(ct);
        if (!c || c->is_float) hs.fail("bad list count type " + quote(ct));
        p.count_type = *c;
        t = hs.next("list item type");
      }
      auto ty = parse_type(t);
      if (!ty) hs.fail("unknown property type " + quote(t));
      p.type = *ty;
      p.name = std::string(hs.next("property name"));
      elems.back().props.push_back(std::move(p));
    } else if (kw == "end_header") {
      hs.skip_line();
      break;
    } else {
      hs.fail("unknown PLY header keyword " + quote(kw));
    }
    if (hs.token_on_line() && kw != "comment" && kw != "obj_info")
      hs.fail("unexpected " + quote(hs.peek()) + " in header line");
    hs.skip_line();
  }
  if (!have_format) hs.fail("PLY header has no format line");

  // Size check before reserving: each element needs at least its minimal encoding.
  const size_t body = hs.pos();
  {
    double need = 0;
    for (auto& e : elems) {
      double each = 0;
      for (auto& p : e.props)
        each += fmt == ASCII ? 2.0 : double(p.is_list ? p.count_type.size : p.type.size);
      hs.check_count(e.count, "'" + e.name + "' element", each, e.line);
      need += double(e.count) * each;
    }
    if (need > double(data.size() - body))
      hs.fail_at(elems.empty() ? hs.line() : elems.front().line,
                 "header announces more data than the file holds (truncated file?)");
  }

  Scanner sc(data, name, body, hs.line());
  sc.set_comments(false);
  std::optional<BinReader> br;
  long body_line = hs.line();
  if (fmt != ASCII) br.emplace(data, body, fmt == BE, name, body_line - 1);
  Source src(fmt == ASCII ? &sc : nullptr, br ? &*br : nullptr);

  MeshData m;
  m.name = name;
  m.N = 0;
  std::vector<Index> faces, edges;
  std::vector<float> face_colors, edge_colors;
  bool vertices_seen = false;
  Index nv = 0;
  std::vector<Index> poly;
  for (auto& e : elems) {
    if (e.name == "vertex") {
      if (vertices_seen) src.fail("more than one vertex element");
      vertices_seen = true;
      int N = 0;
      std::vector<int> slot(e.props.size(), -1), cslot(e.props.size(), -1);
      bool has_color = false;
      for (size_t i = 0; i < e.props.size(); ++i) {
        if (e.props[i].is_list) continue;
        slot[i] = coord_slot(e.props[i].name);
        cslot[i] = slot[i] < 0 ? color_slot(e.props[i].name) : -1;
        N = std::max(N, slot[i] + 1);
        has_color = has_color || cslot[i] >= 0;
      }
      std::vector<int> seen(size_t(std::max(N, 1)), 0);
      for (int s : slot)
        if (s >= 0) seen[s]++;
      for (int i = 0; i < N; ++i)
        if (seen[i] != 1)
          sc.fail_at(e.line,
                     "vertex coordinate property " + std::to_string(i) +
                         (seen[i] ? " given twice"
                                  : " missing (coordinates are x y z w x4 x5 ..., consecutively)"));
      if (N < 2) sc.fail_at(e.line, "vertex element has no x and y properties");
      m.N = N;
      nv = Index(e.count);
      reserve_huge(m.positions, size_t(nv) * N);  // before the first touch (core/memory.hpp)
      m.positions.resize(size_t(nv) * N);
      if (has_color) m.vertex_colors.assign(size_t(nv) * 4, 1.0f);
      for (Index v = 0; v < nv; ++v)
        for (size_t i = 0; i < e.props.size(); ++i) {
          const Property& p = e.props[i];
          if (p.is_list) {
            double n = src.get(p.count_type, "list count");
            for (long long j = 0; j < (long long)n; ++j) src.get(p.type, "list item");
            continue;
          }
          double x = src.get(p.type, "vertex property");
          if (slot[i] >= 0)
            m.positions[size_t(v) * N + slot[i]] = x;
          else if (cslot[i] >= 0)
            m.vertex_colors[size_t(v) * 4 + cslot[i]] = float(p.type.is_float ? x : x / 255.0);
        }
    } else if (e.name == "face" || e.name == "edge") {
      const bool is_face = e.name == "face";
      if (!vertices_seen)
        sc.fail_at(e.line, "element " + quote(e.name) + " before the vertex element");
      int list_prop = -1, v1 = -1, v2 = -1;
      bool has_color = false;
      for (size_t i = 0; i < e.props.size(); ++i) {
        const auto& p = e.props[i];
        if (p.is_list && list_prop < 0 && (p.name == "vertex_indices" || p.name == "vertex_index"))
          list_prop = int(i);
        if (!p.is_list && p.name == "vertex1") v1 = int(i);
        if (!p.is_list && p.name == "vertex2") v2 = int(i);
        if (!p.is_list && color_slot(p.name) >= 0) has_color = true;
      }
      if (is_face && list_prop < 0) sc.fail_at(e.line, "face element has no vertex_indices list");
      if (!is_face && (v1 < 0 || v2 < 0))
        sc.fail_at(e.line, "edge element needs vertex1 and vertex2 properties");
      auto& out = is_face ? faces : edges;
      auto& cols = is_face ? face_colors : edge_colors;
      reserve_huge(out, size_t(e.count) * (is_face ? 3 : 2));
      for (long long f = 0; f < e.count; ++f) {
        float rgba[4] = {1, 1, 1, 1};
        Index a = -1, b = -1;
        poly.clear();
        for (size_t i = 0; i < e.props.size(); ++i) {
          const Property& p = e.props[i];
          if (p.is_list) {
            double n = src.get(p.count_type, "list count");
            if (!(n >= 0))
              src.fail(std::isnan(n) ? "list count is not a number" : "negative list count");
            // Every entry takes at least one byte: a count beyond the rest of the file is a
            // truncation (and never reaches the integer conversion of the loop below).
            const bool past_end = n > double(fmt == ASCII ? sc.remaining() : br->remaining());
            if (int(i) == list_prop) {
              if (n < 3)
                src.fail("face " + std::to_string(f) + " has " + std::to_string(long(n)) +
                         " vertices (a polygon needs at least 3)");
              if (past_end) src.fail("face " + std::to_string(f) + " is truncated");
            }
            if (past_end) src.fail("list property '" + p.name + "' is truncated");
            for (long long j = 0; j < (long long)n; ++j) {
              double x = src.get(p.type, "vertex index");
              if (int(i) != list_prop) continue;
              if (x < 0 || x >= nv || x != std::floor(x))
                src.fail("vertex index " + index_text(x) + " out of range [0, " +
                         std::to_string(nv) + ")");
              poly.push_back(Index(x));
            }
            continue;
          }
          double x = src.get(p.type, "property");
          if (int(i) == v1 || int(i) == v2) {
            if (x < 0 || x >= nv || x != std::floor(x))
              src.fail("vertex index " + index_text(x) + " out of range [0, " + std::to_string(nv) +
                       ")");
            (int(i) == v1 ? a : b) = Index(x);
          } else if (int c = color_slot(p.name); c >= 0) {
            rgba[c] = float(p.type.is_float ? x : x / 255.0);
          }
        }
        int copies = 1;
        if (is_face) {
          if (Index r = detail::repeated_vertex(poly.data(), int(poly.size())); r >= 0)
            src.fail("face " + std::to_string(f) + " repeats vertex " + std::to_string(r));
          detail::fan_triangulate(poly.data(), int(poly.size()), out);
          copies = int(poly.size()) - 2;
        } else {
          if (a == b)
            src.fail("edge " + std::to_string(f) + " repeats vertex " + std::to_string(a));
          out.push_back(a);
          out.push_back(b);
        }
        if (has_color)
          for (int c = 0; c < copies; ++c) cols.insert(cols.end(), rgba, rgba + 4);
      }
    } else {
      // Skip any other element (materials, tetrahedra of private extensions, ...).
      for (long long i = 0; i < e.count; ++i)
        for (auto& p : e.props) {
          if (p.is_list) {
            double n = src.get(p.count_type, "list count");
            // A float count (or a huge one) must not reach the integer cast: that is UB.
            if (!(n >= 0) || n > double(std::numeric_limits<int>::max()))
              src.fail("list count out of range");
            for (long long j = 0; j < (long long)n; ++j) src.get(p.type, "list item");
          } else {
            src.get(p.type, "property");
          }
        }
      if (opts.warnings && e.count > 0)
        opts.warnings->push_back(name + ": skipped PLY element " + quote(e.name));
    }
  }
  if (fmt == ASCII && !sc.at_end())
    sc.fail("unexpected " + quote(sc.peek()) + " after the last element");
  if (!vertices_seen) hs.fail("PLY file has no vertex element");
  if (!faces.empty() || edges.empty()) {
    m.K = 2;
    m.simplices = std::move(faces);
    m.simplex_colors = std::move(face_colors);
    if (!edges.empty() && opts.warnings)
      opts.warnings->push_back(name + ": dropped the edge element (the file also has faces)");
  } else {
    m.K = 1;
    m.simplices = std::move(edges);
    m.simplex_colors = std::move(edge_colors);
  }
  return m;
}

namespace {

void put_scalar(std::string& out, bool binary, double x) {
  if (!binary) {
    detail::append_double(out, x);
    return;
  }
  char b[8];
  std::memcpy(b, &x, 8);  // the writer runs on little-endian hosts (x86-64, aarch64)
  out.append(b, 8);
}
void put_u8(std::string& out, bool binary, int x) {
  if (!binary) {
    detail::append_int(out, x);
    return;
  }
  out.push_back(static_cast<char>(static_cast<unsigned char>(x)));
}
void put_i32(std::string& out, bool binary, std::int32_t x) {
  if (!binary) {
    detail::append_int(out, x);
    return;
  }
  char b[4];
  std::memcpy(b, &x, 4);
  out.append(b, 4);
}
int to_byte(float c) {
  return std::clamp(int(std::lround(double(c) * 255.0)), 0, 255);
}

}  // namespace

std::string write_ply(const MeshData& m, bool binary) {
  detail::check_mesh_for_writing(m);
  static_assert(std::endian::native == std::endian::little,
                "binary PLY writer assumes little-endian");
  if (m.K != 1 && m.K != 2)
    throw IoError("PLY holds curves or surfaces, not K=" + std::to_string(m.K) +
                  "; use .swc or .mesh");
  if (m.N < 2) throw IoError("PLY needs at least x and y coordinates");
  static const char* kNames[] = {"x", "y", "z", "w"};
  const bool vc = !m.vertex_colors.empty(), scol = !m.simplex_colors.empty();
  std::string out = "ply\nformat ";
  out += binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
  out += "comment written by spacewalk\n";
  out += "element vertex " + std::to_string(m.num_vertices()) + "\n";
  for (int i = 0; i < m.N; ++i) {
    out += "property double ";
    if (i < 4)
      out += kNames[i];
    else
      out += 'x', out += std::to_string(i);
    out += '\n';
  }
  if (vc)
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  if (m.K == 2) {
    out += "element face " + std::to_string(m.num_simplices()) + "\n";
    out += "property list uchar int vertex_indices\n";
  } else {
    out += "element edge " + std::to_string(m.num_simplices()) + "\n";
    out += "property int vertex1\nproperty int vertex2\n";
  }
  if (scol)
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  out += "end_header\n";
  out.reserve(out.size() + m.positions.size() * (binary ? 8 : 12) + m.simplices.size() * 6);
  for (Index v = 0; v < m.num_vertices(); ++v) {
    for (int i = 0; i < m.N; ++i) {
      if (i && !binary) out += ' ';
      put_scalar(out, binary, m.positions[size_t(v) * m.N + i]);
    }
    if (vc)
      for (int i = 0; i < 4; ++i) {
        if (!binary) out += ' ';
        put_u8(out, binary, to_byte(m.vertex_colors[size_t(v) * 4 + i]));
      }
    if (!binary) out += '\n';
  }
  const int k1 = m.K + 1;
  for (Index s = 0; s < m.num_simplices(); ++s) {
    if (m.K == 2) {
      put_u8(out, binary, 3);
    }
    for (int i = 0; i < k1; ++i) {
      if (!binary && (i || m.K == 2)) out += ' ';
      put_i32(out, binary, m.simplices[size_t(s) * k1 + i]);
    }
    if (scol)
      for (int i = 0; i < 4; ++i) {
        if (!binary) out += ' ';
        put_u8(out, binary, to_byte(m.simplex_colors[size_t(s) * 4 + i]));
      }
    if (!binary) out += '\n';
  }
  return out;
}

}  // namespace sw::io
