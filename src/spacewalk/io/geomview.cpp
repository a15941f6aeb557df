#include <spacewalk/core/memory.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/detail/scanner.hpp>
#include <spacewalk/io/geomview.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

namespace sw::io {
namespace {

using detail::BinReader;
using detail::quote;
using detail::Rgba;
using detail::Scanner;
namespace fs = std::filesystem;

/// Geomview objects and commands that spacewalk does not read (reported by name).
constexpr const char* kUnsupportedObjects[] = {
    "INST", "TLIST",  "GROUP", "COMMENT", "BEZ", "BBP",  "SPHERE", "QUAD",
    "POLY", "NDMESH", "BOX",   "define",  ":",   "geom", "camera", "window"};

/// A parsed Geomview header keyword such as "CNOFF", "4uvMESH", "nSKEL" or "OFF BINARY".
struct Keyword {
  enum Base { OFF, MESH, SKEL, VECT } base = OFF;
  std::string text;
  bool texture_st = false, texture_u = false, color = false, normals = false, four = false,
       ndim = false, z_only = false, wrap_u = false, wrap_v = false, binary = false;
};

/// Parse the prefix letters of a keyword; nullopt when the token is not one.
std::optional<Keyword> parse_keyword(std::string_view tok) {
  Keyword kw;
  kw.text = std::string(tok);
  std::string_view prefix;
  auto ends = [&](std::string_view s) {
    return tok.size() >= s.size() && tok.substr(tok.size() - s.size()) == s;
  };
  std::string_view allowed;
  if (ends("OFF")) {
    kw.base = Keyword::OFF, prefix = tok.substr(0, tok.size() - 3), allowed = "SCN4n";
  } else if (ends("MESH")) {
    kw.base = Keyword::MESH, prefix = tok.substr(0, tok.size() - 4), allowed = "USCNZ4uvn";
  } else if (ends("SKEL")) {
    kw.base = Keyword::SKEL, prefix = tok.substr(0, tok.size() - 4), allowed = "4n";
  } else if (ends("VECT")) {
    kw.base = Keyword::VECT, prefix = tok.substr(0, tok.size() - 4), allowed = "4n";
  } else {
    return std::nullopt;
  }
  for (size_t i = 0; i < prefix.size(); ++i) {
    char c = prefix[i];
    if (allowed.find(c) == std::string_view::npos) return std::nullopt;
    bool* flag = nullptr;
    switch (c) {
      case 'S':
        if (i + 1 >= prefix.size() || prefix[i + 1] != 'T') return std::nullopt;
        ++i;
        flag = &kw.texture_st;
        break;
      case 'U':
        flag = &kw.texture_u;
        break;
      case 'C':
        flag = &kw.color;
        break;
      case 'N':
        flag = &kw.normals;
        break;
      case 'Z':
        flag = &kw.z_only;
        break;
      case '4':
        flag = &kw.four;
        break;
      case 'u':
        flag = &kw.wrap_u;
        break;
      case 'v':
        flag = &kw.wrap_v;
        break;
      case 'n':
        flag = &kw.ndim;
        break;
      default:
        return std::nullopt;
    }
    if (*flag) return std::nullopt;  // repeated prefix letter
    *flag = true;
  }
  return kw;
}

/// How the numbers of one vertex map to a point of R^N.
struct VertexLayout {
  int stored = 3;    ///< position components in the file (before Z elision)
  int N = 3;         ///< resulting dimension
  int divisor = -1;  ///< index of the homogeneous component, or -1 (Euclidean)
  bool z_only = false;
  int extra = 0;       ///< numbers after the position that are skipped (normals, texture)
  bool color = false;  ///< 4 colour numbers after the normals
};

VertexLayout make_layout(const Keyword& kw, int ndim, const ReadOptions& opts) {
  VertexLayout L;
  if (kw.ndim) {
    L.stored = kw.four ? ndim + 1 : ndim;
    L.N = ndim;
    if (kw.four) L.divisor = 0;  // 4nOFF: homogeneous divisor first (Geomview HPointN)
  } else if (kw.four) {
    L.stored = 4;
    L.N = opts.homogeneous_4off ? 3 : 4;
    if (opts.homogeneous_4off) L.divisor = 3;
  }
  L.z_only = kw.z_only;
  L.color = kw.color;
  // Normals are 3-D in Geomview; texture coordinates are (s,t), or 3-D with the U prefix.
  L.extra = (kw.normals ? 3 : 0);
  L.extra += kw.texture_u ? 3 : (kw.texture_st ? 2 : 0);
  return L;
}

/// Numbers of text one vertex needs at the very least (2 bytes per number, "0 ").
double min_vertex_bytes(const VertexLayout& L) {
  return 2.0 * ((L.z_only ? L.stored - 2 : L.stored) + L.extra + (L.color ? 4 : 0));
}

/// Read one vertex through `num` (text or binary), appending its N coordinates and colour.
template <class NextNumber, class Fail>
void read_vertex(const VertexLayout& L, NextNumber&& num, Fail&& fail, double u, double v,
                 std::vector<double>& pos, std::vector<float>* colors) {
  double c[detail::kMaxDimension + 1];
  int first = 0;
  if (L.z_only) {
    c[0] = u, c[1] = v;
    first = 2;
  }
  for (int i = first; i < L.stored; ++i) c[i] = num("vertex coordinate");
  for (int i = 0; i < L.extra; ++i) num("vertex normal/texture value");
  if (L.color) {
    Rgba rgba;
    for (int i = 0; i < 4; ++i) rgba[i] = static_cast<float>(num("vertex colour"));
    if (colors) colors->insert(colors->end(), rgba.begin(), rgba.end());
  }
  if (L.divisor < 0) {
    for (int i = 0; i < L.stored; ++i) pos.push_back(c[i]);
    return;
  }
  double w = c[L.divisor];
  if (w == 0.0) fail("homogeneous coordinate is 0 (point at infinity)");
  for (int i = 0; i < L.stored; ++i) {
    if (i == L.divisor) continue;
    double x = c[i] / w;
    if (!std::isfinite(x)) fail("homogeneous division gives a non-finite coordinate");
    pos.push_back(x);
  }
}

/// Collect the tokens left on the current line (at most 5), stopping at a closing brace.
int rest_of_line(Scanner& sc, std::string_view* toks) {
  int n = 0;
  while (n < 5 && sc.token_on_line()) {
    if (sc.text()[sc.pos()] == '}') break;
    toks[n++] = sc.next("colour");
  }
  return n;
}

/// A trailing colour spec (index, RGB, RGBA) or none; fails on anything else.
std::optional<Rgba> trailing_color(Scanner& sc, const char* what) {
  std::string_view toks[5];
  int n = rest_of_line(sc, toks);
  if (n == 0) return std::nullopt;
  if (n == 1) {
    long long idx;
    if (!detail::parse_int(toks[0], idx))
      sc.fail(std::string("bad colour index ") + quote(toks[0]) + " after " + what);
    return detail::palette_color(idx);
  }
  if (n == 3 || n == 4) return detail::parse_color(sc, toks, n);
  sc.fail(std::to_string(n) + (n == 5 ? " or more" : "") + " values after the " + what +
          " (expected nothing, a colour index, RGB or RGBA)");
}

/// Per-element colours collected while reading; nothing is stored until the first colour
/// appears (then earlier elements get the default), so colourless files cost nothing.
struct ColorCollector {
  std::vector<float> colors;
  size_t count = 0;
  bool any = false;
  void add(const std::optional<Rgba>& c, int copies) {
    if (c && !any) {
      any = true;
      colors.reserve((count + size_t(copies)) * 4);
      for (size_t i = 0; i < count; ++i)
        colors.insert(colors.end(), detail::kDefaultColor.begin(), detail::kDefaultColor.end());
    }
    count += size_t(copies);
    if (!any) return;
    const Rgba& v = c ? *c : detail::kDefaultColor;
    for (int i = 0; i < copies; ++i) colors.insert(colors.end(), v.begin(), v.end());
  }
  void store(std::vector<float>& out) {
    if (any) out = std::move(colors);
  }
};

class GeomviewReader {
 public:
  explicit GeomviewReader(const ReadOptions& opts) : opts_(opts) {}

  MeshData parse_text(std::string_view text, const std::string& name) {
    Scanner sc(text, name);
    sc.set_punctuation(true);
    MeshData m = object(sc, 0);
    if (!sc.at_end())
      sc.fail("unexpected " + quote(sc.peek()) +
              " after the end of the object (more elements than the header announced?)");
    m.name = name;
    return m;
  }

 private:
  MeshData object(Scanner& sc, int nest) {
    if (nest > kMaxObjectNesting)
      sc.fail("objects nested deeper than " + std::to_string(kMaxObjectNesting));
    auto tok = sc.next("Geomview object");
    long kwline = sc.line();
    if (tok == "{") {
      MeshData m = object(sc, nest + 1);
      auto close = sc.next("'}' closing the object");
      if (close != "}") sc.fail("expected '}' closing the object, found " + quote(close));
      return m;
    }
    if (tok == "appearance") {
      skip_block(sc, "appearance");
      return object(sc, nest);
    }
    if (tok == "=") return object(sc, nest);
    if (tok == "<") return include(sc, sc.next("file name after '<'"));
    if (tok == "LIST") return list(sc, nest);
    auto kw = parse_keyword(tok);
    if (!kw) {
      for (auto* u : kUnsupportedObjects)
        if (tok.substr(0, std::string_view(u).size()) == u)
          sc.fail("Geomview object " + quote(tok) + " is not supported");
      sc.fail("unknown keyword " + quote(tok));
    }
    // "OFF BINARY": binary data starts after the end of this line.
    if (sc.token_on_line() && sc.text().substr(sc.pos(), 6) == "BINARY") {
      sc.next("BINARY");
      kw->binary = true;
      if (sc.token_on_line()) sc.fail("unexpected " + quote(sc.peek()) + " after BINARY");
      sc.skip_line();
    }
    switch (kw->base) {
      case Keyword::OFF:
        return kw->binary ? off_binary(sc, *kw, kwline) : off_text(sc, *kw);
      case Keyword::MESH:
        if (kw->binary) sc.fail_at(kwline, "binary MESH is not supported (only binary OFF)");
        return mesh(sc, *kw);
      case Keyword::SKEL:
        if (kw->binary) sc.fail_at(kwline, "binary SKEL is not supported (only binary OFF)");
        return skel(sc, *kw);
      case Keyword::VECT:
        if (kw->binary) sc.fail_at(kwline, "binary VECT is not supported (only binary OFF)");
        return vect(sc, *kw);
    }
    sc.fail("unreachable");
  }

  /// Skip `{ ... }` with nested braces (appearance blocks carry nothing we use).
  static void skip_block(Scanner& sc, const char* what) {
    auto open = sc.next("'{'");
    if (open != "{") sc.fail(std::string("expected '{' after ") + what + ", found " + quote(open));
    long start = sc.line();
    int depth = 1;
    while (depth > 0) {
      if (sc.at_end())
        sc.fail_at(start, std::string("unterminated ") + what + " block (missing '}')");
      auto t = sc.next("'}'");
      if (t == "{") ++depth;
      if (t == "}") --depth;
    }
  }

  MeshData list(Scanner& sc, int nest) {
    MeshData acc;
    bool first = true;
    while (!sc.at_end() && sc.peek() != "}") {
      MeshData child = object(sc, nest + 1);
      if (first) {
        acc = std::move(child);
        first = false;
      } else {
        merge(acc, std::move(child), sc);
      }
    }
    return acc;
  }

  /// LIST policy: keep the highest simplex dimension K (children of lower K lose their
  /// simplices, noted in warnings), pad every point to the largest N with zeros.
  void merge(MeshData& acc, MeshData child, const Scanner& sc) {
    auto pad = [](MeshData& m, int N) {
      if (m.N == N) return;
      std::vector<double> p;
      p.reserve(size_t(m.num_vertices()) * N);
      for (Index v = 0; v < m.num_vertices(); ++v) {
        for (int i = 0; i < m.N; ++i) p.push_back(m.positions[size_t(v) * m.N + i]);
        for (int i = m.N; i < N; ++i) p.push_back(0.0);
      }
      m.positions = std::move(p);
      m.N = N;
    };
    auto warn = [&](const MeshData& dropped) {
      if (opts_.warnings && dropped.num_simplices() > 0)
        opts_.warnings->push_back(
            sc.file() + ": LIST: dropped " + std::to_string(dropped.num_simplices()) +
            " simplices of dimension " + std::to_string(dropped.K) + " (kept dimension " +
            std::to_string(std::max(acc.K, dropped.K)) + ")");
    };
    const int N = std::max(acc.N, child.N);
    pad(acc, N);
    pad(child, N);
    if (child.K > acc.K) {
      warn(acc);
      acc.simplices.clear();
      acc.simplex_colors.clear();
      acc.K = child.K;
    } else if (child.K < acc.K) {
      warn(child);
      child.simplices.clear();
      child.simplex_colors.clear();
      child.K = acc.K;
    }
    const Index offset = acc.num_vertices();
    const Index acc_s = acc.num_simplices();
    // Colours: if either side has them, both get them (defaults for the side without).
    if (!child.vertex_colors.empty() && acc.vertex_colors.empty())
      for (Index v = 0; v < offset; ++v)
        acc.vertex_colors.insert(acc.vertex_colors.end(), detail::kDefaultColor.begin(),
                                 detail::kDefaultColor.end());
    if (!child.simplex_colors.empty() && acc.simplex_colors.empty())
      for (Index s = 0; s < acc_s; ++s)
        acc.simplex_colors.insert(acc.simplex_colors.end(), detail::kDefaultColor.begin(),
                                  detail::kDefaultColor.end());
    acc.positions.insert(acc.positions.end(), child.positions.begin(), child.positions.end());
    for (Index v : child.simplices) acc.simplices.push_back(v + offset);
    acc.vertex_colors.insert(acc.vertex_colors.end(), child.vertex_colors.begin(),
                             child.vertex_colors.end());
    acc.simplex_colors.insert(acc.simplex_colors.end(), child.simplex_colors.begin(),
                              child.simplex_colors.end());
    detail::complete_colors(acc);
  }

  MeshData include(Scanner& sc, std::string_view tok) {
    std::string name(tok);
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = name.substr(1, name.size() - 2);
    fs::path p(name);
    if (p.is_relative()) p = fs::path(sc.file()).parent_path() / p;
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(p, ec);
    std::string key = ec ? p.lexically_normal().string() : canon.string();
    if (stack_.empty()) {  // the including file itself belongs to the chain
      fs::path self = fs::weakly_canonical(fs::path(sc.file()), ec);
      stack_.push_back(ec ? sc.file() : self.string());
    }
    if (std::find(stack_.begin(), stack_.end(), key) != stack_.end()) {
      std::string chain;
      for (auto& s : stack_) chain += s + " -> ";
      sc.fail("include loop: " + chain + key);
    }
    if (int(stack_.size()) > kMaxIncludeDepth)
      sc.fail("includes nested deeper than " + std::to_string(kMaxIncludeDepth));
    std::string text;
    try {
      text = detail::read_file(p.string());
    } catch (const ParseError& e) {
      sc.fail("cannot include " + quote(name) + ": " + e.message());
    }
    stack_.push_back(key);
    struct Pop {
      std::vector<std::string>& s;
      ~Pop() { s.pop_back(); }
    } pop{stack_};
    return parse_text(text, p.string());
  }

  int read_ndim(Scanner& sc, const Keyword& kw) {
    if (!kw.ndim) return 0;
    long long n = sc.integer("dimension after " + kw.text);
    if (n < 1 || n > detail::kMaxDimension)
      sc.fail("dimension " + std::to_string(n) + " out of range [1, " +
              std::to_string(detail::kMaxDimension) + "]");
    return int(n);
  }

  auto text_num(Scanner& sc) {
    return [&sc](const char* what) { return sc.number(what); };
  }
  static auto text_fail(Scanner& sc) {
    return [&sc](const char* msg) { sc.fail(msg); };
  }

  MeshData off_text(Scanner& sc, const Keyword& kw) {
    MeshData m;
    m.K = 2;
    const int ndim = read_ndim(sc, kw);
    const VertexLayout L = make_layout(kw, ndim, opts_);
    m.N = L.N;
    const long long nv = sc.count("vertex", min_vertex_bytes(L));
    const long long nf = sc.count("face", 8.0);  // "3 0 1 2\n" at the very least
    sc.integer("edge count");
    reserve_huge(m.positions, size_t(nv) * L.N);
    if (L.color) m.vertex_colors.reserve(size_t(nv) * 4);
    auto num = text_num(sc);
    auto fail = text_fail(sc);
    for (long long i = 0; i < nv; ++i)
      read_vertex(L, num, fail, 0, 0, m.positions, &m.vertex_colors);
    reserve_huge(m.simplices, size_t(nf) * 3);
    ColorCollector fc;
    std::vector<Index> poly;
    const Index NV = Index(nv);
    for (long long f = 0; f < nf; ++f) {
      long long k = sc.integer("face vertex count");
      if (k < 3)
        sc.fail("face " + std::to_string(f) + " has " + std::to_string(k) +
                " vertices (a polygon needs at least 3)");
      if (double(k) * 2 > double(sc.remaining()))
        sc.fail("face " + std::to_string(f) + " announces " + std::to_string(k) +
                " vertices but the file ends first");
      poly.resize(size_t(k));
      for (long long j = 0; j < k; ++j) poly[j] = sc.index(NV, "vertex index");
      if (Index r = detail::repeated_vertex(poly.data(), int(k)); r >= 0)
        sc.fail("face " + std::to_string(f) + " repeats vertex " + std::to_string(r));
      detail::fan_triangulate(poly.data(), int(k), m.simplices);
      fc.add(trailing_color(sc, "face"), int(k - 2));
    }
    fc.store(m.simplex_colors);
    return m;
  }

  MeshData off_binary(Scanner& sc, const Keyword& kw, long kwline) {
    MeshData m;
    m.K = 2;
    BinReader br(sc.text(), sc.pos(), true, sc.file(), kwline);
    auto num = [&br](const char* what) {
      float f = br.f32(what);
      if (!std::isfinite(f)) br.fail(std::string("non-finite ") + what);
      return double(f);
    };
    auto fail = [&br](const char* msg) { br.fail(msg); };
    int ndim = 0;
    if (kw.ndim) {
      int n = br.i32("dimension");
      if (n < 1 || n > detail::kMaxDimension)
        br.fail("dimension " + std::to_string(n) + " out of range");
      ndim = n;
    }
    const VertexLayout L = make_layout(kw, ndim, opts_);
    m.N = L.N;
    long long nv = br.i32("vertex count"), nf = br.i32("face count");
    br.i32("edge count");
    Scanner rest(sc.text(), sc.file(), br.pos(), kwline);
    rest.check_count(nv, "vertex", 2.0 * min_vertex_bytes(L), kwline);  // 4 bytes per float
    rest.check_count(nf, "face", 20.0, kwline);  // count + 3 indices + colour count
    reserve_huge(m.positions, size_t(nv) * L.N);
    for (long long i = 0; i < nv; ++i)
      read_vertex(L, num, fail, 0, 0, m.positions, &m.vertex_colors);
    reserve_huge(m.simplices, size_t(nf) * 3);
    ColorCollector fc;
    std::vector<Index> poly;
    for (long long f = 0; f < nf; ++f) {
      int k = br.i32("face vertex count");
      if (k < 3)
        br.fail("face " + std::to_string(f) + " has " + std::to_string(k) +
                " vertices (a polygon needs at least 3)");
      if (size_t(k) * 4 > br.remaining()) br.fail("face " + std::to_string(f) + " is truncated");
      poly.resize(size_t(k));
      for (int j = 0; j < k; ++j) {
        int v = br.i32("vertex index");
        if (v < 0 || v >= nv)
          br.fail("vertex index " + std::to_string(v) + " out of range [0, " + std::to_string(nv) +
                  ")");
        poly[j] = v;
      }
      if (Index r = detail::repeated_vertex(poly.data(), k); r >= 0)
        br.fail("face " + std::to_string(f) + " repeats vertex " + std::to_string(r));
      detail::fan_triangulate(poly.data(), k, m.simplices);
      int nc = br.i32("face colour count");
      std::optional<Rgba> c;
      if (nc == 1) {
        // A colour-map index, stored as a float: a whole number (as the text form requires),
        // checked before any conversion to an integer (a float out of its range is undefined
        // behaviour: found by the CI fuzz run, fuzz_off).
        const float x = br.f32("colour index");
        if (!(x == std::floor(x) && std::abs(x) < 2147483648.0f))
          br.fail("face " + std::to_string(f) + ": colour index " + fmt::format("{}", x) +
                  " is not a whole number in range");
        c = detail::palette_color(static_cast<long long>(x));
      } else if (nc == 3 || nc == 4) {
        Rgba rgba{0, 0, 0, 1};
        for (int i = 0; i < nc; ++i) rgba[i] = float(num("face colour"));
        c = rgba;
      } else if (nc != 0) {
        br.fail("face " + std::to_string(f) + " has " + std::to_string(nc) +
                " colour values (expected 0, 1, 3 or 4)");
      }
      fc.add(c, k - 2);
    }
    fc.store(m.simplex_colors);
    sc.set_pos(br.pos(), kwline);
    return m;
  }

  MeshData mesh(Scanner& sc, const Keyword& kw) {
    MeshData m;
    m.K = 2;
    const int ndim = read_ndim(sc, kw);
    if (kw.z_only && (kw.ndim ? ndim + (kw.four ? 1 : 0) : (kw.four ? 4 : 3)) < 3)
      sc.fail("Z" + std::string("MESH needs at least 3 position components"));
    const VertexLayout L = make_layout(kw, ndim, opts_);
    m.N = L.N;
    long long nu = sc.integer("MESH u count"), nvv = sc.integer("MESH v count");
    long line = sc.line();
    if (nu < 1 || nvv < 1)
      sc.fail("MESH size " + std::to_string(nu) + "x" + std::to_string(nvv) +
              " (both must be at least 1)");
    if (nu > detail::kMaxCount || nvv > detail::kMaxCount) sc.fail("MESH size exceeds 2^31-1");
    sc.check_count(nu * nvv, "MESH vertex", min_vertex_bytes(L), line);
    if (kw.wrap_u && nu < 3) sc.fail("u-wrapped MESH needs at least 3 columns");
    if (kw.wrap_v && nvv < 3) sc.fail("v-wrapped MESH needs at least 3 rows");
    const long long nverts = nu * nvv;
    m.positions.reserve(size_t(nverts) * L.N);
    auto num = text_num(sc);
    auto fail = text_fail(sc);
    for (long long v = 0; v < nvv; ++v)
      for (long long u = 0; u < nu; ++u)
        read_vertex(L, num, fail, double(u), double(v), m.positions, &m.vertex_colors);
    // Quads in row-major order (v outer, u inner); quad (u,v) -> triangles
    // (a,b,c), (a,c,d) with a=(u,v), b=(u+1,v), c=(u+1,v+1), d=(u,v+1): diagonal a-c.
    const long long qu = kw.wrap_u ? nu : nu - 1, qv = kw.wrap_v ? nvv : nvv - 1;
    if (qu * qv * 2 > detail::kMaxCount) sc.fail("MESH has more than 2^31-1 triangles");
    m.simplices.reserve(size_t(qu * qv * 6));
    auto id = [&](long long u, long long v) { return Index((v % nvv) * nu + (u % nu)); };
    for (long long v = 0; v < qv; ++v)
      for (long long u = 0; u < qu; ++u) {
        Index a = id(u, v), b = id(u + 1, v), c = id(u + 1, v + 1), d = id(u, v + 1);
        m.simplices.insert(m.simplices.end(), {a, b, c, a, c, d});
      }
    return m;
  }

  MeshData skel(Scanner& sc, const Keyword& kw) {
    MeshData m;
    m.K = 1;
    const int ndim = read_ndim(sc, kw);
    const VertexLayout L = make_layout(kw, ndim, opts_);
    m.N = L.N;
    const long long nv = sc.count("vertex", min_vertex_bytes(L));
    const long long npl = sc.count("polyline", 4.0);
    m.positions.reserve(size_t(nv) * L.N);
    auto num = text_num(sc);
    auto fail = text_fail(sc);
    for (long long i = 0; i < nv; ++i) read_vertex(L, num, fail, 0, 0, m.positions, nullptr);
    ColorCollector sc_colors;
    std::vector<Index> poly;
    for (long long p = 0; p < npl; ++p) {
      long long k = sc.integer("polyline vertex count");
      if (k < 1)
        sc.fail("polyline " + std::to_string(p) + " has " + std::to_string(k) + " vertices");
      if (double(k) * 2 > double(sc.remaining()))
        sc.fail("polyline " + std::to_string(p) + " announces " + std::to_string(k) +
                " vertices but the file ends first");
      poly.resize(size_t(k));
      for (long long j = 0; j < k; ++j) {
        poly[j] = sc.index(Index(nv), "vertex index");
        if (j > 0 && poly[j] == poly[j - 1])
          sc.fail("polyline " + std::to_string(p) + " repeats vertex " + std::to_string(poly[j]) +
                  " in consecutive positions");
      }
      for (long long j = 0; j + 1 < k; ++j)
        m.simplices.insert(m.simplices.end(), {poly[j], poly[j + 1]});
      sc_colors.add(trailing_color(sc, "polyline"), int(k - 1));
    }
    sc_colors.store(m.simplex_colors);
    return m;
  }

  MeshData vect(Scanner& sc, const Keyword& kw) {
    MeshData m;
    m.K = 1;
    const int ndim = read_ndim(sc, kw);
    const VertexLayout L = make_layout(kw, ndim, opts_);
    m.N = L.N;
    long line = sc.line();
    const long long npl = sc.count("polyline", 4.0);  // its vertex and colour counts
    const long long nv = sc.count("vertex", min_vertex_bytes(L));
    const long long nc = sc.count("colour", 8.0);
    (void)line;
    std::vector<int> nverts(static_cast<size_t>(npl)), ncols(static_cast<size_t>(npl));
    long long total_v = 0, total_c = 0;
    for (long long p = 0; p < npl; ++p) {
      long long k = sc.integer("polyline vertex count");
      if (k == 0 || k > detail::kMaxCount || k < -detail::kMaxCount)
        sc.fail("polyline " + std::to_string(p) + " has vertex count " + std::to_string(k));
      nverts[p] = int(k);
      total_v += std::llabs(k);
    }
    if (total_v != nv)
      sc.fail("polyline vertex counts add up to " + std::to_string(total_v) + ", header says " +
              std::to_string(nv));
    for (long long p = 0; p < npl; ++p) {
      long long c = sc.integer("polyline colour count");
      long long k = std::llabs(nverts[p]);
      if (c != 0 && c != 1 && c != k)
        sc.fail("polyline " + std::to_string(p) + " has " + std::to_string(c) +
                " colours (expected 0, 1 or its vertex count " + std::to_string(k) + ")");
      ncols[p] = int(c);
      total_c += c;
    }
    if (total_c != nc)
      sc.fail("polyline colour counts add up to " + std::to_string(total_c) + ", header says " +
              std::to_string(nc));
    m.positions.reserve(size_t(nv) * L.N);
    auto num = text_num(sc);
    auto fail = text_fail(sc);
    for (long long i = 0; i < nv; ++i) read_vertex(L, num, fail, 0, 0, m.positions, nullptr);
    std::vector<Rgba> colors(static_cast<size_t>(nc));
    for (auto& c : colors)
      for (int i = 0; i < 4; ++i) c[i] = float(sc.number("colour component"));
    // Segments: consecutive vertices of each polyline; a closed one (negative count) of at
    // least 3 vertices also joins its last vertex to its first.
    Index base = 0;
    size_t ci = 0;
    Rgba current = detail::kDefaultColor;  // polylines without colour keep the previous one
    std::vector<Rgba> vcol;
    std::vector<Rgba> scol;
    for (long long p = 0; p < npl; ++p) {
      const int k = std::abs(nverts[p]);
      const bool closed = nverts[p] < 0 && k >= 3;
      std::vector<Rgba> pc(size_t(k), current);
      if (ncols[p] == 1) {
        std::fill(pc.begin(), pc.end(), colors[ci]);
      } else if (ncols[p] == k) {
        std::copy(colors.begin() + long(ci), colors.begin() + long(ci) + k, pc.begin());
      }
      if (ncols[p] > 0) current = pc.back();
      ci += size_t(ncols[p]);
      for (int j = 0; j < k; ++j) vcol.push_back(pc[j]);
      for (int j = 0; j + 1 < k; ++j) {
        m.simplices.insert(m.simplices.end(), {base + j, base + j + 1});
        scol.push_back(pc[j]);
      }
      if (closed) {
        m.simplices.insert(m.simplices.end(), {base + k - 1, base});
        scol.push_back(pc[k - 1]);
      }
      base += k;
    }
    if (nc > 0) {
      for (auto& c : vcol) m.vertex_colors.insert(m.vertex_colors.end(), c.begin(), c.end());
      for (auto& c : scol) m.simplex_colors.insert(m.simplex_colors.end(), c.begin(), c.end());
    }
    return m;
  }

  const ReadOptions& opts_;
  std::vector<std::string> stack_;  ///< canonical paths of the files being read (loops)
};

std::string header_for(const MeshData& m, std::string_view base, bool always_ndim, bool color) {
  std::string h = color ? "C" : "";
  if (!always_ndim && m.N == 3) return h + std::string(base) + "\n";
  if (!always_ndim && m.N == 4) return h + "4" + std::string(base) + "\n";
  return h + "n" + std::string(base) + "\n" + std::to_string(m.N) + "\n";
}

void append_color(std::string& out, const float* c) {
  for (int i = 0; i < 4; ++i) {
    out += ' ';
    detail::append_double(out, c[i]);
  }
}

}  // namespace

bool looks_like_geomview(std::string_view text) {
  Scanner sc(text, "");
  sc.set_punctuation(true);
  if (sc.at_end()) return false;
  auto t = sc.next("");
  if (t == "{" || t == "<" || t == "LIST" || t == "appearance") return true;
  for (auto* u : kUnsupportedObjects)
    if (t == u) return true;
  return parse_keyword(t).has_value();
}

MeshData read_geomview(std::string_view text, const std::string& name, const ReadOptions& opts) {
  GeomviewReader r(opts);
  return r.parse_text(text, name);
}

std::string write_off(const MeshData& m, bool always_ndim) {
  detail::check_mesh_for_writing(m);
  if (m.K != 2)
    throw IoError("OFF holds surfaces (K=2), not K=" + std::to_string(m.K) +
                  "; use .swc (any K), .vect (curves) or .mesh (tetrahedra)");
  const bool vc = !m.vertex_colors.empty();
  std::string out = header_for(m, "OFF", always_ndim, vc);
  out.reserve(out.size() + m.positions.size() * 12 + m.simplices.size() * 8);
  detail::append_int(out, m.num_vertices());
  out += ' ';
  detail::append_int(out, m.num_simplices());
  out += " 0\n";
  for (Index v = 0; v < m.num_vertices(); ++v) {
    for (int i = 0; i < m.N; ++i) {
      if (i) out += ' ';
      detail::append_double(out, m.positions[size_t(v) * m.N + i]);
    }
    if (vc) append_color(out, &m.vertex_colors[size_t(v) * 4]);
    out += '\n';
  }
  const bool sc = !m.simplex_colors.empty();
  for (Index s = 0; s < m.num_simplices(); ++s) {
    out += '3';
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      detail::append_int(out, m.simplices[size_t(s) * 3 + i]);
    }
    if (sc) append_color(out, &m.simplex_colors[size_t(s) * 4]);
    out += '\n';
  }
  return out;
}

std::string write_vect(const MeshData& m) {
  detail::check_mesh_for_writing(m);
  if (m.K != 1)
    throw IoError("VECT holds curves (K=1), not K=" + std::to_string(m.K) + "; use .swc or .off");
  const Index S = m.num_simplices();
  std::vector<char> used(size_t(S), 0), vused(size_t(m.num_vertices()), 0);
  struct Poly {
    std::vector<Index> v;
    bool closed = false;
    Index first_seg = -1;
  };
  std::vector<Poly> polys;
  const auto& X = m.simplices;
  for (Index s = 0; s < S; ++s) {
    if (used[s]) continue;
    Poly p;
    p.first_seg = s;
    p.v = {X[2 * s], X[2 * s + 1]};
    used[s] = 1;
    // Extend with the following segments while they continue from the current end.
    for (Index t = s + 1; t < S && !used[t] && X[2 * t] == p.v.back(); ++t) {
      Index b = X[2 * t + 1];
      if (b == p.v.front() && p.v.size() >= 3) {
        used[t] = 1;
        p.closed = true;
        break;
      }
      if (std::find(p.v.begin(), p.v.end(), b) != p.v.end()) break;
      p.v.push_back(b);
      used[t] = 1;
    }
    for (Index v : p.v) vused[v] = 1;
    polys.push_back(std::move(p));
  }
  for (Index v = 0; v < m.num_vertices(); ++v)
    if (!vused[v]) polys.push_back({{v}, false, -1});
  const bool vc = !m.vertex_colors.empty(), scol = !m.simplex_colors.empty();
  std::string out;
  if (m.N == 3)
    out = "VECT\n";
  else if (m.N == 4)
    out = "4VECT\n";
  else
    out = "nVECT\n" + std::to_string(m.N) + "\n";
  long long nv = 0, nc = 0;
  for (auto& p : polys) {
    nv += long(p.v.size());
    nc += vc ? long(p.v.size()) : (scol && p.first_seg >= 0 ? 1 : 0);
  }
  out += std::to_string(polys.size()) + " " + std::to_string(nv) + " " + std::to_string(nc) + "\n";
  for (size_t i = 0; i < polys.size(); ++i) {
    out += (i ? " " : "");
    detail::append_int(out, polys[i].closed ? -long(polys[i].v.size()) : long(polys[i].v.size()));
  }
  out += "\n";
  for (size_t i = 0; i < polys.size(); ++i) {
    out += (i ? " " : "");
    detail::append_int(out,
                       vc ? long(polys[i].v.size()) : (scol && polys[i].first_seg >= 0 ? 1 : 0));
  }
  out += "\n";
  for (auto& p : polys)
    for (Index v : p.v) {
      for (int i = 0; i < m.N; ++i) {
        if (i) out += ' ';
        detail::append_double(out, m.positions[size_t(v) * m.N + i]);
      }
      out += '\n';
    }
  for (auto& p : polys) {
    if (vc) {
      for (Index v : p.v) {
        append_color(out, &m.vertex_colors[size_t(v) * 4]);
        out += '\n';
      }
    } else if (scol && p.first_seg >= 0) {
      append_color(out, &m.simplex_colors[size_t(p.first_seg) * 4]);
      out += '\n';
    }
  }
  return out;
}

}  // namespace sw::io
