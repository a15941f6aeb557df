// TetGen / Triangle .node + .ele / .face / .edge (tetgen.hpp).
#include <spacewalk/io/detail/cells.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/tetgen.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <list>

namespace sw::io {

namespace {

namespace fs = std::filesystem;
using detail::Scanner;

/// Largest number of attributes per point or cell a header may announce.
constexpr long long kMaxAttributes = 1024;

std::string lower_extension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

struct Nodes {
  int dim = 3;
  long long count = 0;
  long long base = 0;
  std::vector<double> positions;
};

Nodes read_nodes(const TetgenText& f) {
  Scanner sc(f.text, f.name);
  Nodes n;
  if (sc.at_end()) sc.fail("empty .node file");
  const long long count = sc.integer("node count");
  const long long dim = sc.integer("dimension");
  const long long attrs = sc.integer("attribute count");
  const long long markers = sc.integer("boundary marker count");
  if (count == 0) sc.fail("0 points: the points are in a .poly file, which is not read");
  if (dim < 1 || dim > detail::kMaxDimension)
    sc.fail(fmt::format("dimension {} out of range [1, {}]", dim, detail::kMaxDimension));
  if (attrs < 0 || attrs > kMaxAttributes) sc.fail(fmt::format("{} point attributes", attrs));
  if (markers != 0 && markers != 1)
    sc.fail(fmt::format("boundary marker count {} (0 or 1)", markers));
  sc.check_count(count, "point", 2.0 * double(1 + dim + attrs + markers), sc.line());
  n.dim = int(dim);
  n.count = count;
  n.positions.reserve(size_t(count) * size_t(dim));
  for (long long i = 0; i < count; ++i) {
    const long long id = sc.integer("point number");
    if (i == 0) {
      if (id != 0 && id != 1)
        sc.fail(
            fmt::format("the first point is number {}; TetGen numbers "
                        "points from 0 or 1",
                        id));
      n.base = id;
    } else if (id != n.base + i) {
      sc.fail(
          fmt::format("point number {} where {} was expected (points are numbered "
                      "consecutively)",
                      id, n.base + i));
    }
    for (long long c = 0; c < dim; ++c) n.positions.push_back(sc.number("point coordinate"));
    for (long long a = 0; a < attrs; ++a) sc.number("point attribute");
    if (markers) sc.integer("boundary marker");
  }
  if (!sc.at_end()) sc.fail("more data than the header's " + std::to_string(count) + " points");
  return n;
}

void read_cells(const TetgenText& f, TetgenCells kind, const Nodes& nodes,
                detail::CellCollector& cells) {
  Scanner sc(f.text, f.name);
  if (sc.at_end()) sc.fail("empty file");
  const long long count = sc.integer("cell count");
  long long per = kind == TetgenCells::kFace ? 3 : 2, attrs = 0, markers = 0;
  if (kind == TetgenCells::kEle) {
    per = sc.integer("nodes per cell");
    attrs = sc.integer("attribute count");
    if (per != 3 && per != 4 && per != 6 && per != 10)
      sc.fail(fmt::format("{} nodes per cell (tetrahedra have 4 or 10, triangles 3 or 6)", per));
    if (attrs < 0 || attrs > kMaxAttributes) sc.fail(fmt::format("{} cell attributes", attrs));
  } else {
    markers = sc.integer("boundary marker count");
    if (markers != 0 && markers != 1)
      sc.fail(fmt::format("boundary marker count {} (0 or 1)", markers));
  }
  sc.check_count(count, "cell", 2.0 * double(1 + per + attrs + markers), sc.line());
  const int k = per == 2 ? 1 : (per == 3 || per == 6) ? 2 : 3;
  const int corners = k + 1;
  const long first_line = sc.line() + 1;
  Index v[4];
  for (long long i = 0; i < count; ++i) {
    sc.integer("cell number");
    for (long long j = 0; j < per; ++j) {
      const long long id = sc.integer("point number");
      if (id < nodes.base || id >= nodes.base + nodes.count)
        sc.fail(fmt::format("point number {} out of range [{}, {}]", id, nodes.base,
                            nodes.base + nodes.count - 1));
      if (j < corners) v[j] = Index(id - nodes.base);
    }
    for (long long a = 0; a < attrs; ++a) sc.number("cell attribute");
    if (markers) sc.integer("boundary marker");
    if (per > corners) cells.note_corners_only();
    if (const Index r = cells.add(k, v, first_line); r >= 0)
      sc.fail(fmt::format("cell {} repeats point {}", i, r + nodes.base));
  }
  if (!sc.at_end()) sc.fail("more data than the header's " + std::to_string(count) + " cells");
}

}  // namespace

bool is_tetgen_path(const std::string& path) {
  const std::string e = lower_extension(path);
  return e == ".node" || e == ".ele" || e == ".face" || e == ".edge";
}

MeshData read_tetgen_texts(const TetgenText& node,
                           const std::vector<std::pair<TetgenCells, TetgenText>>& cells,
                           const ReadOptions& opts) {
  Nodes nodes = read_nodes(node);
  detail::CellCollector collector;
  for (const auto& [kind, text] : cells) read_cells(text, kind, nodes, collector);
  MeshData m;
  m.name = node.name;
  m.N = nodes.dim;
  m.positions = std::move(nodes.positions);
  std::move(collector).finish(m, cells.empty() ? node.name : cells.front().second.name, opts, 0);
  return m;
}

MeshData read_tetgen(const std::string& path, std::string_view text, const ReadOptions& opts) {
  const std::string ext = lower_extension(path);
  const std::string stem = path.substr(0, path.size() - ext.size());
  const std::string e = fs::path(path).extension().string();  // keep the case the user wrote
  auto sibling = [&](const char* x) {
    std::string s = stem + x;
    if (e != ext)  // an upper-case extension: look for upper-case siblings
      std::transform(s.end() - long(std::strlen(x)), s.end(), s.end() - long(std::strlen(x)),
                     [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return s;
  };
  std::list<std::string> storage;  // stable addresses for the views
  auto load = [&](const std::string& p) -> std::string_view {
    if (p == path) return text;
    storage.push_back(detail::read_file(p));
    return storage.back();
  };
  const std::string node_path = sibling(".node");
  std::error_code ec;
  if (node_path != path && !fs::exists(node_path, ec))
    throw ParseError(path, 0, "TetGen cells without their points: " + node_path + " is missing");
  std::vector<std::pair<TetgenCells, TetgenText>> cells;
  auto add = [&](TetgenCells kind, const std::string& p) { cells.push_back({kind, {p, load(p)}}); };
  if (ext == ".face") {
    add(TetgenCells::kFace, path);
  } else if (ext == ".edge") {
    add(TetgenCells::kEdge, path);
  } else {
    for (auto [kind, x] : {std::pair{TetgenCells::kEle, ".ele"},
                           {TetgenCells::kFace, ".face"},
                           {TetgenCells::kEdge, ".edge"}}) {
      const std::string p = sibling(x);
      if (p == path || fs::exists(p, ec)) add(kind, p);
    }
    if (cells.empty())
      throw ParseError(path, 0,
                       "TetGen points without cells: none of " + sibling(".ele") + ", " +
                           sibling(".face") + ", " + sibling(".edge") + " exists");
  }
  const TetgenText node{node_path, load(node_path)};
  MeshData m = read_tetgen_texts(node, cells, opts);
  m.name = path;
  return m;
}

}  // namespace sw::io
