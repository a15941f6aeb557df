#include <spacewalk/core/error.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/detail/scanner.hpp>
#include <spacewalk/io/stl.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace sw::io {

namespace {

/// Corners with bit-identical coordinates become one vertex.
class CornerIndex {
 public:
  explicit CornerIndex(MeshData& m) : m_(m) {}
  Index add(double x, double y, double z) {
    Key k{x + 0.0, y + 0.0, z + 0.0};  // -0 and 0 are the same point
    auto [it, fresh] = ids_.try_emplace(k, m_.num_vertices());
    if (fresh) m_.positions.insert(m_.positions.end(), {k.x, k.y, k.z});
    return it->second;
  }

 private:
  struct Key {
    double x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      std::uint64_t a, b, c;
      std::memcpy(&a, &k.x, 8), std::memcpy(&b, &k.y, 8), std::memcpy(&c, &k.z, 8);
      return size_t(a * 0x9E3779B97F4A7C15ull ^ b * 0xC2B2AE3D27D4EB4Full ^
                    c * 0x165667B19E3779F9ull);
    }
  };
  MeshData& m_;
  std::unordered_map<Key, Index, Hash> ids_;
};

/// Append a triangle unless two corners coincide (a degenerate STL facet carries no
/// surface; counted in the warnings).
void add_triangle(MeshData& m, const Index v[3], long long& dropped) {
  if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
    ++dropped;
    return;
  }
  m.simplices.insert(m.simplices.end(), {v[0], v[1], v[2]});
}

void finish(MeshData& m, long long dropped, const std::string& name, const ReadOptions& opts) {
  if (m.simplices.empty()) throw ParseError(name, 0, "STL file has no (non-degenerate) triangle");
  if (dropped && opts.warnings)
    opts.warnings->push_back(
        fmt::format("{}: {} degenerate STL facets (repeated corners) dropped", name, dropped));
}

MeshData read_binary(std::string_view b, const std::string& name, const ReadOptions& opts) {
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + 80, 4);  // little-endian: every platform spacewalk builds on
  MeshData m;
  m.N = 3;
  m.K = 2;
  m.name = name;
  m.positions.reserve(size_t(n) * 3);
  m.simplices.reserve(size_t(n) * 3);
  CornerIndex corners(m);
  long long dropped = 0;
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* p = b.data() + 84 + size_t(t) * 50 + 12;  // skip the normal
    Index v[3];
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, p + 12 * c, 12);
      for (float f : xyz)
        if (!std::isfinite(f))
          throw ParseError(name, 0,
                           fmt::format("binary STL triangle {}: non-finite coordinate", t));
      v[c] = corners.add(xyz[0], xyz[1], xyz[2]);
    }
    add_triangle(m, v, dropped);
  }
  finish(m, dropped, name, opts);
  return m;
}

MeshData read_ascii(std::string_view text, const std::string& name, const ReadOptions& opts) {
  detail::Scanner sc(text, name);
  auto expect = [&](std::string_view word) {
    const std::string_view t = sc.next(word);
    if (t != word) sc.fail(fmt::format("expected '{}', got {}", word, detail::quote(t)));
  };
  expect("solid");
  if (sc.token_on_line()) sc.skip_line();  // the solid's name
  MeshData m;
  m.N = 3;
  m.K = 2;
  m.name = name;
  CornerIndex corners(m);
  long long dropped = 0;
  while (true) {
    if (sc.at_end()) sc.fail("missing 'endsolid'");
    const std::string_view t = sc.next("facet or endsolid");
    if (t == "endsolid") break;
    if (t != "facet")
      sc.fail(fmt::format("expected 'facet' or 'endsolid', got {}", detail::quote(t)));
    expect("normal");
    for (int i = 0; i < 3; ++i) sc.number("normal component");
    expect("outer");
    expect("loop");
    Index v[3];
    for (int c = 0; c < 3; ++c) {
      expect("vertex");
      double xyz[3];
      for (double& x : xyz) {
        x = sc.number("vertex coordinate");
        if (!std::isfinite(x)) sc.fail("non-finite vertex coordinate");
      }
      v[c] = corners.add(xyz[0], xyz[1], xyz[2]);
    }
    expect("endloop");
    expect("endfacet");
    add_triangle(m, v, dropped);
  }
  finish(m, dropped, name, opts);
  return m;
}

}  // namespace

bool looks_like_binary_stl(std::string_view b) {
  if (b.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + 80, 4);
  return b.size() == 84 + 50 * std::uint64_t(n);
}

MeshData read_stl(std::string_view bytes, const std::string& name, const ReadOptions& opts) {
  if (looks_like_binary_stl(bytes)) return read_binary(bytes, name, opts);
  const size_t first = bytes.find_first_not_of(" \t\r\n");
  // Not text STL: no "solid" keyword, or a NUL byte (never in text, usual in a binary header
  // or its float data): a truncated or padded binary file.
  const bool text = first != std::string_view::npos && bytes.substr(first, 5) == "solid" &&
                    bytes.find('\0') == std::string_view::npos;
  if (bytes.size() >= 84 && !text) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    throw ParseError(name, 0,
                     fmt::format("binary STL of {} triangles must be {} bytes, the file has {}", n,
                                 84 + 50 * std::uint64_t(n), bytes.size()));
  }
  return read_ascii(bytes, name, opts);
}

std::string write_stl(const MeshData& m, bool binary) {
  detail::check_mesh_for_writing(m);
  static const char* kWhat[] = {"points", "a curve", "a surface", "a 3-manifold"};
  if (m.K != 2 || m.N != 3)
    throw IoError(
        fmt::format("STL holds triangles in R^3; this mesh is {} in R^{} (use .vtk, "
                    ".mesh or .swc)",
                    kWhat[m.K], m.N));
  const Index ns = m.num_simplices();
  if (binary && std::uint64_t(ns) > 0xffffffffu)
    throw IoError("binary STL holds at most 2^32-1 triangles");
  auto corner = [&](Index s, int c) {
    const double* p = m.positions.data() + size_t(m.simplices[size_t(s) * 3 + c]) * 3;
    return Vec3(p[0], p[1], p[2]);
  };
  auto normal = [&](Index s) {
    const Vec3 n = (corner(s, 1) - corner(s, 0)).cross(corner(s, 2) - corner(s, 0));
    const double len = n.norm();
    return len > 0 && std::isfinite(len) ? Vec3(n / len) : Vec3::Zero();
  };
  std::string out;
  if (binary) {
    out.assign(80, ' ');
    const std::string_view header = "spacewalk binary STL";
    out.replace(0, header.size(), header);
    auto put32 = [&](std::uint32_t u) {
      for (int i = 0; i < 4; ++i) out.push_back(char((u >> (8 * i)) & 0xff));
    };
    auto putf = [&](double x) {
      const float f = static_cast<float>(x);
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      put32(u);
    };
    for (double x : m.positions)
      if (!std::isfinite(static_cast<float>(x)))
        throw IoError(
            fmt::format("coordinate {} does not fit the float32 of binary STL (use "
                        "--format stl-ascii)",
                        x));
    put32(std::uint32_t(ns));
    out.reserve(84 + size_t(ns) * 50);
    for (Index s = 0; s < ns; ++s) {
      const Vec3 n = normal(s);
      for (int i = 0; i < 3; ++i) putf(n[i]);
      for (int c = 0; c < 3; ++c) {
        const Vec3 p = corner(s, c);
        for (int i = 0; i < 3; ++i) putf(p[i]);
      }
      out.append(2, '\0');
    }
    return out;
  }
  out = "solid spacewalk\n";
  auto triple = [&](const Vec3& v) {
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      detail::append_double(out, v[i]);
    }
    out += '\n';
  };
  for (Index s = 0; s < ns; ++s) {
    out += "facet normal";
    triple(normal(s));
    out += " outer loop\n";
    for (int c = 0; c < 3; ++c) {
      out += "  vertex";
      triple(corner(s, c));
    }
    out += " endloop\nendfacet\n";
  }
  out += "endsolid spacewalk\n";
  return out;
}

}  // namespace sw::io
