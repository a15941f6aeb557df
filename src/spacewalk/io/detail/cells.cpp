#include <spacewalk/core/error.hpp>
#include <spacewalk/io/detail/cells.hpp>
#include <spacewalk/io/detail/common.hpp>

#include <fmt/format.h>

namespace sw::io::detail {

Index CellCollector::add(int k, const Index* v, long line) {
  if (Index r = repeated_vertex(v, k + 1); r >= 0) return r;
  if (cells_[k].empty() && !first_line_[k]) first_line_[k] = line;
  cells_[k].insert(cells_[k].end(), v, v + k + 1);
  return -1;
}

Index CellCollector::add_polygon(const Index* v, int m, long line) {
  if (Index r = repeated_vertex(v, m); r >= 0) return r;
  if (cells_[2].empty() && !first_line_[2]) first_line_[2] = line;
  fan_triangulate(v, m, cells_[2]);
  return -1;
}

void CellCollector::add_point(long line) {
  if (!points_++) first_line_[0] = line;
}

void CellCollector::finish(MeshData& m, const std::string& name, const ReadOptions& opts,
                           long line_if_empty) && {
  int K = 0;
  for (int k = 3; k >= 1 && !K; --k)
    if (!cells_[k].empty()) K = k;
  if (!K)
    throw ParseError(name, line_if_empty,
                     points_ ? "only point cells: no line, triangle or tetrahedron to walk"
                             : "no cells: no line, triangle or tetrahedron to walk");
  m.K = K;
  m.simplices = std::move(cells_[K]);
  if (!opts.warnings) return;
  auto warn = [&](long line, const std::string& what) {
    opts.warnings->push_back(line > 0 ? fmt::format("{}:{}: {}", name, line, what)
                                      : fmt::format("{}: {}", name, what));
  };
  for (int k = 1; k <= 3; ++k)
    if (k != K && !cells_[k].empty())
      warn(first_line_[k], fmt::format("skipped {} simplices of dimension {} (kept dimension {})",
                                       cells_[k].size() / (k + 1), k, K));
  if (points_)
    warn(first_line_[0], fmt::format("skipped {} point cells (kept dimension {})", points_, K));
  if (corners_only_)
    warn(0, fmt::format("{} higher-order cells read by their corner vertices (straight edges)",
                        corners_only_));
}

}  // namespace sw::io::detail
