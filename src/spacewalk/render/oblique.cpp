// Oblique first views (oblique.hpp): coverage by rasterising the projected simplices on a
// coarse grid.
#include <spacewalk/render/oblique.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace sw::render {
namespace {

/// Cells per side of the coverage grid (over the projection's bounding square).
constexpr int kGrid = 192;

double cross2(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Area of the convex hull of points (Andrew's monotone chain).
double hull_area(std::vector<Vec2> p) {
  if (p.size() < 3) return 0;
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  double a = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const Vec2& u = h[i];
    const Vec2& w = h[(i + 1) % h.size()];
    a += u.x() * w.y() - u.y() * w.x();
  }
  return 0.5 * std::abs(a);
}

// Mark the grid cells whose centres lie in triangle abc (grid coordinates).
void fill(std::vector<char>& grid, Vec2 a, Vec2 b, Vec2 c) {
  const double area = cross2(a, b, c);
  if (area == 0) return;
  if (area < 0) std::swap(b, c);
  const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()})))),
            x1 = std::min(kGrid - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()})))),
            y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()})))),
            y1 = std::min(kGrid - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Vec2 p(x + 0.5, y + 0.5);
      if (cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0)
        grid[size_t(y) * kGrid + size_t(x)] = 1;
    }
}

}  // namespace

double coverage(const SimplicialComplex& mesh, const ViewFrame& f, const ViewOptions& v,
                double radius, const Mat3& turn) {
  const Index nv = mesh.num_vertices();
  if (f.dimension() != mesh.ambient_dimension() || nv == 0 || mesh.num_simplices() == 0) return 0;
  ViewOptions plain = v;
  plain.turn = Mat3::Identity();
  const Camera cam = make_camera(plain, radius, 1.0);
  std::vector<Vec3> q(static_cast<size_t>(nv));
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (Index i = 0; i < nv; ++i) {
    q[size_t(i)] = project_to_volume(f, cam, mesh.position(i)).head<3>();
    lo = lo.cwiseMin(q[size_t(i)]), hi = hi.cwiseMax(q[size_t(i)]);
  }
  const Vec3 e = hi - lo;
  const double face = std::max({e.x() * e.y(), e.y() * e.z(), e.x() * e.z()});
  if (!(face > 0)) return 0;
  std::vector<Vec2> p(q.size());
  for (size_t i = 0; i < q.size(); ++i) p[i] = (turn * q[i]).head<2>();
  if (mesh.simplex_dimension() < 2) return hull_area(std::move(p)) / face;
  Vec2 plo = p[0], phi = p[0];
  for (const Vec2& x : p) plo = plo.cwiseMin(x), phi = phi.cwiseMax(x);
  const double side = std::max((phi - plo).maxCoeff(), 1e-300), cell = side / kGrid;
  for (Vec2& x : p) x = (x - plo) / cell;
  std::vector<char> grid(size_t(kGrid) * kGrid, 0);
  const int k = mesh.simplex_dimension();
  for (Index s = 0; s < mesh.num_simplices(); ++s) {
    const auto sv = mesh.simplex(s);
    // A 3-manifold's shadow is its tetrahedra's: every face of each.
    for (int a = 0; a <= k; ++a)
      for (int b = a + 1; b <= k; ++b)
        for (int c = b + 1; c <= k; ++c)
          fill(grid, p[size_t(sv[a])], p[size_t(sv[b])], p[size_t(sv[c])]);
  }
  const double covered = double(std::count(grid.begin(), grid.end(), 1));
  return covered * cell * cell / face;
}

Mat3 oblique_turn(const SimplicialComplex& mesh, const ViewFrame& f, const ViewOptions& v,
                  double radius) {
  const Mat3 first = default_turn();
  double best = coverage(mesh, f, v, radius, first);
  if (best >= kMinCoverage) return first;
  Mat3 chosen = first;
  // Views from 32 directions, none along an axis: 8 headings between the axes, 4 elevations.
  for (int yaw = 0; yaw < 360; yaw += 45)
    for (int pitch : {-55, -25, 25, 55}) {
      const Mat3 t = (Eigen::AngleAxisd(pitch * M_PI / 180, Vec3::UnitX()) *
                      Eigen::AngleAxisd((yaw + 22.5) * M_PI / 180, Vec3::UnitY()))
                         .toRotationMatrix();
      const double c = coverage(mesh, f, v, radius, t);
      if (c > best) best = c, chosen = t;
    }
  return chosen;
}

}  // namespace sw::render
