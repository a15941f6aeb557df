// gmsh MSH 2.2 and 4.1 (gmsh.hpp): sections read in order by one Scanner; binary blocks are
// decoded in place after their text line, and the scanner steps over them.
#include <spacewalk/io/detail/cells.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/gmsh.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace sw::io {

namespace {

using detail::quote;
using detail::Scanner;

/// A gmsh element type: node count, dimension, corner nodes used (0: refused), name.
struct ElementType {
  int nodes = 0;
  int dim = 0;
  int corners = 0;
  const char* name = nullptr;
};

ElementType element_type(long long t) {
  switch (t) {
    case 1:
      return {2, 1, 2, "2-node line"};
    case 2:
      return {3, 2, 3, "3-node triangle"};
    case 3:
      return {4, 2, 4, "4-node quadrangle"};
    case 4:
      return {4, 3, 4, "4-node tetrahedron"};
    case 5:
      return {8, 3, 0, "8-node hexahedron"};
    case 6:
      return {6, 3, 0, "6-node prism"};
    case 7:
      return {5, 3, 0, "5-node pyramid"};
    case 8:
      return {3, 1, 2, "3-node line"};
    case 9:
      return {6, 2, 3, "6-node triangle"};
    case 10:
      return {9, 2, 4, "9-node quadrangle"};
    case 11:
      return {10, 3, 4, "10-node tetrahedron"};
    case 12:
      return {27, 3, 0, "27-node hexahedron"};
    case 13:
      return {18, 3, 0, "18-node prism"};
    case 14:
      return {14, 3, 0, "14-node pyramid"};
    case 15:
      return {1, 0, 1, "point"};
    case 16:
      return {8, 2, 4, "8-node quadrangle"};
    case 17:
      return {20, 3, 0, "20-node hexahedron"};
    case 18:
      return {15, 3, 0, "15-node prism"};
    case 19:
      return {13, 3, 0, "13-node pyramid"};
    case 20:
      return {9, 2, 3, "9-node triangle"};
    case 21:
      return {10, 2, 3, "10-node triangle"};
    case 22:
      return {12, 2, 3, "12-node triangle"};
    case 23:
      return {15, 2, 3, "15-node triangle"};
    case 24:
      return {15, 2, 3, "15-node triangle"};
    case 25:
      return {21, 2, 3, "21-node triangle"};
    case 26:
      return {4, 1, 2, "4-node line"};
    case 27:
      return {5, 1, 2, "5-node line"};
    case 28:
      return {6, 1, 2, "6-node line"};
    case 29:
      return {20, 3, 4, "20-node tetrahedron"};
    case 30:
      return {35, 3, 4, "35-node tetrahedron"};
    case 31:
      return {56, 3, 4, "56-node tetrahedron"};
    case 92:
      return {64, 3, 0, "64-node hexahedron"};
    case 93:
      return {125, 3, 0, "125-node hexahedron"};
    default:
      return {};
  }
}

class GmshReader {
 public:
  GmshReader(std::string_view bytes, const std::string& name) : bytes_(bytes), sc_(bytes, name) {
    sc_.set_comments(false);
  }
  MeshData read(const ReadOptions& opts);

 private:
  [[noreturn]] void fail(const std::string& m) const { sc_.fail(m); }
  [[noreturn]] void fail_at(long line, const std::string& m) const { sc_.fail_at(line, m); }

  void mesh_format();
  void nodes();
  void elements();
  void skip_section(std::string_view section);
  void expect_end(std::string_view section);

  // Binary values at the scanner's position (bounds-checked, byte order from the marker).
  std::uint64_t raw(int size, std::string_view what) {
    if (sc_.remaining() < size_t(size))
      fail_at(section_line_,
              fmt::format("binary {}: unexpected end of data (expected {})", section_, what));
    const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data() + sc_.pos());
    std::uint64_t v = 0;
    for (int i = 0; i < size; ++i) v |= std::uint64_t(p[big_ ? size - 1 - i : i]) << (8 * i);
    sc_.skip_bytes(size_t(size));
    return v;
  }
  long long i32(std::string_view what) { return std::int32_t(std::uint32_t(raw(4, what))); }
  long long size_t_value(std::string_view what) {
    const std::uint64_t v = raw(data_size_, what);
    return v > std::uint64_t(1) << 62 ? -1 : (long long)v;
  }
  double f64(std::string_view what) {
    const std::uint64_t u = raw(8, what);
    double d;
    std::memcpy(&d, &u, 8);
    return d;
  }
  /// An integer of the section: text, or binary of `size` bytes (4: int, 0: size_t).
  long long integer(std::string_view what, int size) {
    if (!binary_) return sc_.integer(what);
    return size == 4 ? i32(what) : size_t_value(what);
  }
  double coordinate() {
    if (!binary_) return sc_.number("node coordinate");
    const double x = f64("node coordinate");
    if (!std::isfinite(x)) fail_at(section_line_, "binary node coordinate is not finite");
    return x;
  }
  /// A count checked against the bytes left (min_bytes per element).
  long long count(std::string_view what, double min_bytes, int size) {
    const long long n = integer(std::string(what) + " count", size);
    sc_.check_count(n, what, min_bytes, binary_ ? section_line_ : sc_.line());
    return n;
  }
  /// A count written as text (MSH 2 writes its counts as text in binary files too).
  long long text_count(std::string_view what, double min_bytes) {
    const long long n = sc_.integer(std::string(what) + " count");
    sc_.check_count(n, what, min_bytes, sc_.line());
    return n;
  }
  Index node_index(long long tag, long long element) const;
  void add_element(long long type, const long long* tags, long long element);

  std::string_view bytes_;
  Scanner sc_;
  int version_ = 0;  ///< 2 or 4
  bool binary_ = false;
  bool big_ = false;
  int data_size_ = 8;
  std::string section_;
  long section_line_ = 0;
  std::vector<long long> tags_;
  std::vector<double> xyz_;
  std::vector<Index> dense_;  ///< tag -> index when the tags are dense enough
  std::unordered_map<long long, Index> sparse_;
  bool have_nodes_ = false, have_elements_ = false;
  detail::CellCollector cells_;
  long elements_line_ = 0;
};

void GmshReader::mesh_format() {
  const std::string_view v = sc_.next("MSH version");
  if (v == "2" || v == "2.0" || v == "2.1" || v == "2.2")
    version_ = 2;
  else if (v == "4.1")
    version_ = 4;
  else
    fail("MSH version " + quote(v) +
         " is not read (spacewalk reads 2.2 and 4.1; gmsh -format msh22 or msh41 writes them)");
  const long long type = sc_.integer("file type");
  if (type != 0 && type != 1) fail(fmt::format("MSH file type {} (0 ASCII, 1 binary)", type));
  binary_ = type == 1;
  const long long ds = sc_.integer("data size");
  if (ds != 4 && ds != 8) fail(fmt::format("MSH data size {} (expected 8, or 4)", ds));
  data_size_ = int(ds);
  if (binary_) {
    sc_.begin_binary("endianness marker");
    if (sc_.remaining() < 4) fail("binary MSH file ends before its endianness marker");
    const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data() + sc_.pos());
    if (p[0] == 1 && !p[1] && !p[2] && !p[3])
      big_ = false;
    else if (p[3] == 1 && !p[0] && !p[1] && !p[2])
      big_ = true;
    else
      fail("binary MSH endianness marker is not the integer 1");
    sc_.skip_bytes(4);
  }
  expect_end("MeshFormat");
}

void GmshReader::expect_end(std::string_view section) {
  const std::string end = "$End" + std::string(section);
  const std::string_view t = sc_.next(end);
  if (t != end)
    fail(fmt::format("expected {}, got {} (more data than the section announced?)", end, quote(t)));
}

void GmshReader::skip_section(std::string_view section) {
  const std::string end = "$End" + std::string(section);
  const size_t at = bytes_.find(end, sc_.pos());
  if (at == std::string_view::npos)
    fail_at(section_line_, fmt::format("section ${} without {}", section, end));
  sc_.skip_bytes(at + end.size() - sc_.pos());
}

void GmshReader::nodes() {
  if (have_nodes_) fail("second $Nodes section");
  have_nodes_ = true;
  if (binary_ && version_ == 4) sc_.begin_binary("nodes");
  const double per_text = 8;  // a tag and 3 coordinates, 2 bytes each
  if (version_ == 2) {
    const long long n = text_count("node", binary_ ? 28 : per_text);
    if (binary_) sc_.begin_binary("nodes");
    tags_.reserve(size_t(n));
    xyz_.reserve(size_t(n) * 3);
    for (long long i = 0; i < n; ++i) {
      tags_.push_back(integer("node tag", 4));
      for (int c = 0; c < 3; ++c) xyz_.push_back(coordinate());
    }
  } else {
    const int st = 0;  // size_t in binary
    const long long blocks = count("node block", binary_ ? 3 * 4 + data_size_ : 8, st);
    const long long n = count("node", binary_ ? data_size_ + 24 : per_text, st);
    integer("minimum node tag", st);
    integer("maximum node tag", st);
    tags_.reserve(size_t(n));
    xyz_.reserve(size_t(n) * 3);
    for (long long b = 0; b < blocks; ++b) {
      const long long dim = integer("entity dimension", 4);
      integer("entity tag", 4);
      const long long parametric = integer("parametric flag", 4);
      if (dim < 0 || dim > 3) fail(fmt::format("node block {}: entity dimension {}", b, dim));
      if (parametric != 0 && parametric != 1)
        fail(fmt::format("node block {}: parametric flag {}", b, parametric));
      const long long in_block = count("node", binary_ ? data_size_ + 24 : per_text, st);
      if (in_block > n - (long long)tags_.size())
        fail(fmt::format("node block {} has {} nodes, more than the {} announced", b, in_block, n));
      for (long long i = 0; i < in_block; ++i) tags_.push_back(integer("node tag", st));
      const int params = parametric ? int(dim) : 0;
      for (long long i = 0; i < in_block; ++i) {
        for (int c = 0; c < 3; ++c) xyz_.push_back(coordinate());
        for (int c = 0; c < params; ++c) coordinate();
      }
    }
    if ((long long)tags_.size() != n)
      fail(fmt::format("$Nodes announces {} nodes, its blocks hold {}", n, tags_.size()));
  }
  expect_end("Nodes");
  // Tags -> file order: a table when the tags are dense, a hash map otherwise.
  long long max_tag = 0;
  for (long long t : tags_) {
    if (t < 0) fail_at(section_line_, fmt::format("negative node tag {}", t));
    max_tag = std::max(max_tag, t);
  }
  const bool dense = max_tag <= 4 * (long long)tags_.size() + 1024;
  if (dense) dense_.assign(size_t(max_tag) + 1, -1);
  for (size_t i = 0; i < tags_.size(); ++i) {
    const bool fresh =
        dense ? dense_[size_t(tags_[i])] < 0 : sparse_.try_emplace(tags_[i], Index(i)).second;
    if (!fresh) fail_at(section_line_, fmt::format("node tag {} defined twice", tags_[i]));
    if (dense) dense_[size_t(tags_[i])] = Index(i);
  }
}

Index GmshReader::node_index(long long tag, long long element) const {
  Index i = -1;
  if (!dense_.empty()) {
    if (tag >= 0 && tag < (long long)dense_.size()) i = dense_[size_t(tag)];
  } else if (auto it = sparse_.find(tag); it != sparse_.end()) {
    i = it->second;
  }
  if (i < 0)
    fail(fmt::format("element {} refers to node {}, which $Nodes does not define", element, tag));
  return i;
}

void GmshReader::add_element(long long type, const long long* tags, long long element) {
  const ElementType t = element_type(type);
  if (t.dim == 0) {
    node_index(tags[0], element);
    cells_.add_point(elements_line_);
    return;
  }
  Index v[4];
  for (int i = 0; i < t.corners; ++i) v[i] = node_index(tags[i], element);
  if (t.nodes != t.corners) cells_.note_corners_only();
  const Index r = t.dim == 2 && t.corners == 4 ? cells_.add_polygon(v, 4, elements_line_)
                                               : cells_.add(t.dim, v, elements_line_);
  if (r >= 0)
    fail(fmt::format("element {} ({}) repeats node {}", element, t.name, tags_[size_t(r)]));
}

void GmshReader::elements() {
  if (!have_nodes_) fail("$Elements before $Nodes");
  if (have_elements_) fail("second $Elements section");
  have_elements_ = true;
  elements_line_ = sc_.line();
  auto checked_type = [&](long long type, long long element) {
    const ElementType t = element_type(type);
    if (!t.name) fail(fmt::format("element {}: unknown gmsh element type {}", element, type));
    if (!t.corners)
      fail(
          fmt::format("element {}: gmsh element type {} ({}) is not a simplex; spacewalk reads "
                      "lines, triangles, quadrangles and tetrahedra (mesh the volume with "
                      "tetrahedra)",
                      element, type, t.name));
    return t;
  };
  long long ids[128];
  if (version_ == 2) {
    const long long n = text_count("element", binary_ ? 16 : 8);
    if (!binary_) {
      for (long long e = 0; e < n; ++e) {
        const long long tag = sc_.integer("element tag");
        const long long type = sc_.integer("element type");
        const ElementType t = checked_type(type, tag);
        const long long ntags = sc_.integer("number of element tags");
        if (ntags < 0 || ntags > 1000) fail(fmt::format("element {} has {} tags", tag, ntags));
        for (long long i = 0; i < ntags; ++i) sc_.integer("element tag");
        for (int i = 0; i < t.nodes; ++i) ids[i] = sc_.integer("element node");
        add_element(type, ids, tag);
      }
    } else {
      sc_.begin_binary("elements");
      long long done = 0;
      while (done < n) {
        const long long type = i32("element type");
        const long long follow = i32("element count");
        const long long ntags = i32("number of element tags");
        const ElementType t = checked_type(type, done);
        if (follow < 1 || follow > n - done)
          fail_at(section_line_, fmt::format("binary element block of {} elements after {} of {}",
                                             follow, done, n));
        if (ntags < 0 || ntags > 1000)
          fail_at(section_line_, fmt::format("binary element block with {} tags", ntags));
        sc_.check_count(follow, "element", 4.0 * double(1 + ntags + t.nodes), section_line_);
        for (long long e = 0; e < follow; ++e) {
          const long long tag = i32("element tag");
          for (long long i = 0; i < ntags; ++i) i32("element tag");
          for (int i = 0; i < t.nodes; ++i) ids[i] = i32("element node");
          add_element(type, ids, tag);
        }
        done += follow;
      }
    }
  } else {
    if (binary_) sc_.begin_binary("elements");
    const int st = 0;
    const long long blocks = count("element block", binary_ ? 12 + data_size_ : 8, st);
    const long long n = count("element", binary_ ? 2 * data_size_ : 4, st);
    integer("minimum element tag", st);
    integer("maximum element tag", st);
    long long done = 0;
    for (long long b = 0; b < blocks; ++b) {
      const long long dim = integer("entity dimension", 4);
      integer("entity tag", 4);
      const long long type = integer("element type", 4);
      const ElementType t = checked_type(type, done);
      if (dim != t.dim)
        fail(
            fmt::format("element block {}: entity dimension {} but elements of type {} ({}) "
                        "have dimension {}",
                        b, dim, type, t.name, t.dim));
      const long long in_block =
          count("element", binary_ ? double(data_size_) * (1 + t.nodes) : 2.0 * (1 + t.nodes), st);
      if (in_block > n - done)
        fail(fmt::format("element block {} has {} elements, more than the {} announced", b,
                         in_block, n));
      for (long long e = 0; e < in_block; ++e) {
        const long long tag = integer("element tag", st);
        for (int i = 0; i < t.nodes; ++i) ids[i] = integer("element node", st);
        add_element(type, ids, tag);
      }
      done += in_block;
    }
    if (done != n)
      fail(fmt::format("$Elements announces {} elements, its blocks hold {}", n, done));
  }
  expect_end("Elements");
}

MeshData GmshReader::read(const ReadOptions& opts) {
  if (sc_.at_end()) fail("empty file");
  const std::string_view first = sc_.peek();
  if (first == "$NOD" || first == "$NOE")
    fail("MSH version 1 is not read (spacewalk reads 2.2 and 4.1; gmsh -format msh22 writes 2.2)");
  bool have_format = false;
  while (!sc_.at_end()) {
    const std::string_view t = sc_.next("section");
    section_line_ = sc_.line();
    if (t.size() < 2 || t[0] != '$')
      fail("expected a $Section, got " + quote(t) + " (more data than a section announced?)");
    section_ = std::string(t.substr(1));
    if (section_ == "MeshFormat") {
      if (have_format) fail("second $MeshFormat");
      have_format = true;
      mesh_format();
      continue;
    }
    if (!have_format) fail("expected $MeshFormat first, got " + quote(t));
    if (section_ == "Nodes")
      nodes();
    else if (section_ == "Elements")
      elements();
    else if (section_.rfind("End", 0) == 0)
      fail("unexpected " + quote(t) + " outside its section");
    else
      skip_section(section_);
  }
  if (!have_format) fail("no $MeshFormat section");
  if (!have_nodes_) fail("no $Nodes section");
  if (!have_elements_) fail("no $Elements section");
  MeshData m;
  m.name = sc_.file();
  m.N = 3;
  m.positions = std::move(xyz_);
  std::move(cells_).finish(m, sc_.file(), opts, elements_line_);
  return m;
}

}  // namespace

bool looks_like_gmsh(std::string_view bytes) {
  Scanner sc(bytes, "");
  sc.set_comments(false);
  if (sc.at_end()) return false;
  const std::string_view t = sc.next("");
  return t == "$MeshFormat" || t == "$NOD" || t == "$NOE";
}

MeshData read_gmsh(std::string_view bytes, const std::string& name, const ReadOptions& opts) {
  GmshReader r(bytes, name);
  return r.read(opts);
}

}  // namespace sw::io
