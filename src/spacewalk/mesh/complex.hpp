#pragma once
/// \file complex.hpp
/// The mesh model: a pure K-dimensional simplicial complex (K = 1 curves, 2 surfaces,
/// 3 3-manifolds) with vertices in R^N (N >= K+1, runtime), built once and then walked.
///
/// Storage is flat: positions (N doubles per vertex), simplices (K+1 indices each), and
/// the generalised winged structure of the paper (§3): for each simplex s and each local
/// facet f (the facet *opposite* local vertex f) the neighbouring simplex across it and the
/// local facet index there. Connectivity is kept apart from positions.
///
/// Policy for special facets (the walker decides what to do with them):
///  - boundary facet (used by one simplex): neighbor = kBoundary;
///  - non-manifold facet (used by 3 or more simplices): neighbor = kNonManifoldBase - fan,
///    where `fan` indexes the list of all half-facets around it (fan_half_facets()).
/// Orientation is not required; orientability is computed (topology.hpp).
#include <spacewalk/core/linalg.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sw {

/// neighbor() of a boundary facet: no simplex lies across it.
inline constexpr Index kBoundary = -1;
inline constexpr Index kNonManifoldBase = -2;  ///< neighbor <= -2: non-manifold fan -(n+2)

/// Raw mesh as a reader or generator produces it, before adjacency is built.
struct MeshData {
  int N = 3;                          ///< ambient dimension
  int K = 2;                          ///< simplex dimension
  std::vector<double> positions;      ///< N per vertex
  std::vector<Index> simplices;       ///< K+1 per simplex
  std::vector<float> vertex_colors;   ///< RGBA per vertex, or empty
  std::vector<float> simplex_colors;  ///< RGBA per simplex, or empty
  std::string name;                   ///< where it came from (file path or shape spec)

  /// \return the number of vertices (positions / N)
  Index num_vertices() const { return N > 0 ? static_cast<Index>(positions.size() / N) : 0; }
  /// \return the number of simplices (indices / (K+1))
  Index num_simplices() const { return static_cast<Index>(simplices.size() / (K + 1)); }
};

/// Options of SimplicialComplex::build.
struct BuildOptions {
  /// Merge vertices closer than weld_tolerance (Geomview MESH seams, CGAL files that list
  /// coincident vertices separately). Simplices that collapse are removed and counted.
  bool weld = false;
  /// Absolute weld distance; <= 0 means default_weld_tolerance() of the data.
  double weld_tolerance = 0.0;
};

/// The weld distance used when none is given: tol::kWeldEdgeRelative × the mean edge length
/// of the simplices (each simplex's edges counted), at least tol::kWeldRelative × the
/// bounding-box diagonal. \pre the data's indices are in range
/// \param data  the raw mesh to be welded
/// \return the absolute weld distance, > 0 for a mesh with an edge of positive length
double default_weld_tolerance(const MeshData& data);

/// A half-facet: local facet f of simplex s, packed as s*(K+1)+f.
using HalfFacet = std::int64_t;

/// A pure K-dimensional simplicial complex in R^N with its facet adjacency, built once by
/// build() and then only read: what every walker, reader and writer works on.
class SimplicialComplex {
 public:
  /// An empty complex (no vertices, no simplices, N = K = 0).
  SimplicialComplex() = default;

  /// Build the complex and its facet adjacency (bulk counting sort of the half-facets on the
  /// smallest vertex of their facet; linear time, no allocation per facet). Non-manifold
  /// fans are numbered in increasing order of their smallest half-facet.
  /// \param data  raw mesh; moved from
  /// \pre 1 <= K <= 3, N >= K, every index in range
  /// \throw MeshError on out-of-range indices, a simplex repeating a vertex (unless it
  ///        appears only after welding, when it is removed), non-finite coordinates, or
  ///        bad dimensions.
  /// \param opts  welding (off by default)
  /// \return the complex with its adjacency, boundary and non-manifold facets
  static SimplicialComplex build(MeshData data, const BuildOptions& opts = {});

  /// \return N, the dimension of the space the vertices live in
  int ambient_dimension() const { return N_; }
  /// \return K: 1 for a curve, 2 for a surface, 3 for a 3-manifold
  int simplex_dimension() const { return K_; }
  /// \return K+1, the vertices of one simplex
  int verts_per_simplex() const { return K_ + 1; }
  /// \return the number of vertices (after welding)
  Index num_vertices() const { return nV_; }
  /// \return the number of simplices (after welding removed collapsed ones)
  Index num_simplices() const { return nS_; }

  /// Coordinates of vertex v (N doubles).
  /// \param v  a vertex, 0 <= v < num_vertices()
  /// \return a read-only view of its N coordinates
  Eigen::Map<const Vec> position(Index v) const { return {&positions_[size_t(v) * N_], N_}; }
  /// Coordinates of vertex v as a raw pointer, for the walkers' inner loops.
  /// \param v  a vertex, 0 <= v < num_vertices()
  /// \return its first coordinate; the N coordinates follow
  const double* position_ptr(Index v) const { return &positions_[size_t(v) * N_]; }
  /// \return every vertex's coordinates, N per vertex
  const std::vector<double>& positions() const { return positions_; }

  /// The K+1 vertex indices of simplex s.
  /// \param s  a simplex, 0 <= s < num_simplices()
  /// \return its K+1 vertices; local facet f is the facet opposite vertex f
  std::span<const Index> simplex(Index s) const {
    return {&simplices_[size_t(s) * (K_ + 1)], size_t(K_ + 1)};
  }
  /// \return every simplex's vertices, K+1 per simplex
  const std::vector<Index>& simplices() const { return simplices_; }

  /// Neighbour across local facet f of s: >= 0 a simplex, kBoundary, or <= kNonManifoldBase.
  /// \param s  a simplex, 0 <= s < num_simplices()
  /// \param f  a local facet, 0 <= f <= K
  /// \return the simplex across the facet, kBoundary, or kNonManifoldBase − (its fan index)
  Index neighbor(Index s, int f) const { return neighbor_[size_t(s) * (K_ + 1) + f]; }
  /// Local facet index in neighbor(s,f) that is the same facet (valid when neighbor >= 0).
  /// \param s  a simplex, 0 <= s < num_simplices()
  /// \param f  a local facet, 0 <= f <= K
  /// \return the local facet of neighbor(s, f) that is this facet
  int neighbor_facet(Index s, int f) const { return neighbor_facet_[size_t(s) * (K_ + 1) + f]; }
  /// \return neighbor(s, f) of every half-facet, at s·(K+1)+f
  const std::vector<Index>& neighbors() const { return neighbor_; }
  /// \return neighbor_facet() of every half-facet, in the order of neighbors()
  const std::vector<std::int8_t>& neighbor_facets() const { return neighbor_facet_; }

  /// \param n  a value of neighbor()
  /// \return whether it marks a boundary facet
  static bool is_boundary(Index n) { return n == kBoundary; }
  /// \param n  a value of neighbor()
  /// \return whether it marks a non-manifold facet (its fan is kNonManifoldBase − n)
  static bool is_nonmanifold(Index n) { return n <= kNonManifoldBase; }
  /// All half-facets (s*(K+1)+f) sharing non-manifold facet number `fan`.
  /// \param fan  a fan index, 0 <= fan < num_nonmanifold_facets()
  /// \return its half-facets (three or more)
  std::span<const HalfFacet> fan(Index fan) const {
    return {&fan_half_facets_[fan_offsets_[fan]],
            size_t(fan_offsets_[fan + 1] - fan_offsets_[fan])};
  }
  /// \return the number of facets shared by three or more simplices
  Index num_nonmanifold_facets() const {
    return fan_offsets_.empty() ? 0 : Index(fan_offsets_.size() - 1);
  }
  /// \return the number of facets used by one simplex only
  Index num_boundary_facets() const { return nBoundary_; }
  /// Simplices removed by welding (collapsed); 0 when welding was off.
  /// \return the count
  Index num_collapsed_simplices() const { return nCollapsed_; }
  /// Vertices merged away by welding.
  /// \return the count (0 when welding was off)
  Index num_welded_vertices() const { return nWelded_; }

  /// \return RGBA per vertex as the file gave them, or empty
  const std::vector<float>& vertex_colors() const { return vertex_colors_; }
  /// \return RGBA per simplex as the file gave them, or empty
  const std::vector<float>& simplex_colors() const { return simplex_colors_; }
  /// \return where the mesh came from (file path or shape spec)
  const std::string& name() const { return name_; }

  /// Back to raw data (for writers).
  /// \return positions, simplices, colours and name as they are after welding
  MeshData to_data() const;

  /// Bytes held by the walking structure (positions, simplices, adjacency).
  /// \return the bytes of those arrays' capacity (colours and name not counted)
  size_t memory_bytes() const;

 private:
  void build_adjacency();
  template <int K>
  void build_adjacency_k();

  int N_ = 0, K_ = 0;
  Index nV_ = 0, nS_ = 0;
  std::vector<double> positions_;
  std::vector<Index> simplices_;
  std::vector<Index> neighbor_;
  std::vector<std::int8_t> neighbor_facet_;
  std::vector<Index> fan_offsets_;
  std::vector<HalfFacet> fan_half_facets_;
  std::vector<float> vertex_colors_, simplex_colors_;
  Index nBoundary_ = 0, nCollapsed_ = 0, nWelded_ = 0;
  std::string name_;
};

/// Check every invariant of the complex: index ranges, no repeated vertex in a simplex,
/// finite coordinates, adjacency symmetric (n(n(s,f)) = s, same facet vertex set), fans
/// consistent (>= 3 members, all the same facet), boundary count.
/// \return human-readable problems; empty when the complex is valid.
/// \param c  the complex to check
std::vector<std::string> validate(const SimplicialComplex& c);

/// default_weld_tolerance() for a complex built without welding (of its data, which the
/// build left unchanged).
/// \param c  a complex built without welding
/// \return the weld distance default_weld_tolerance(data) gives for the data it was built of
double default_weld_tolerance(const SimplicialComplex& c);

/// How many vertices welding `c` at distance `tol` would merge away: build() with weld and
/// this tolerance reports the same as num_welded_vertices(), but nothing is built. O(V) time
/// and memory for vertices spread over space (they are sorted along a direction, not hashed).
/// \pre c was built without welding
/// \param c    the complex
/// \param tol  the weld distance
/// \return the number of vertices welding would merge into others
Index count_weld_merges(const SimplicialComplex& c, double tol);

}  // namespace sw
