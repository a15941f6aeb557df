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

  Index num_vertices() const { return N > 0 ? static_cast<Index>(positions.size() / N) : 0; }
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
double default_weld_tolerance(const MeshData& data);

/// A half-facet: local facet f of simplex s, packed as s*(K+1)+f.
using HalfFacet = std::int64_t;

class SimplicialComplex {
 public:
  SimplicialComplex() = default;

  /// Build the complex and its facet adjacency (bulk counting sort of the half-facets on the
  /// smallest vertex of their facet; linear time, no allocation per facet). Non-manifold
  /// fans are numbered in increasing order of their smallest half-facet.
  /// \param data  raw mesh; moved from
  /// \pre 1 <= K <= 3, N >= K, every index in range
  /// \throw MeshError on out-of-range indices, a simplex repeating a vertex (unless it
  ///        appears only after welding, when it is removed), non-finite coordinates, or
  ///        bad dimensions.
  static SimplicialComplex build(MeshData data, const BuildOptions& opts = {});

  int ambient_dimension() const { return N_; }  ///< N
  int simplex_dimension() const { return K_; }  ///< K
  int verts_per_simplex() const { return K_ + 1; }
  Index num_vertices() const { return nV_; }
  Index num_simplices() const { return nS_; }

  /// Coordinates of vertex v (N doubles).
  Eigen::Map<const Vec> position(Index v) const { return {&positions_[size_t(v) * N_], N_}; }
  const double* position_ptr(Index v) const { return &positions_[size_t(v) * N_]; }
  const std::vector<double>& positions() const { return positions_; }

  /// The K+1 vertex indices of simplex s.
  std::span<const Index> simplex(Index s) const {
    return {&simplices_[size_t(s) * (K_ + 1)], size_t(K_ + 1)};
  }
  const std::vector<Index>& simplices() const { return simplices_; }

  /// Neighbour across local facet f of s: >= 0 a simplex, kBoundary, or <= kNonManifoldBase.
  Index neighbor(Index s, int f) const { return neighbor_[size_t(s) * (K_ + 1) + f]; }
  /// Local facet index in neighbor(s,f) that is the same facet (valid when neighbor >= 0).
  int neighbor_facet(Index s, int f) const { return neighbor_facet_[size_t(s) * (K_ + 1) + f]; }
  const std::vector<Index>& neighbors() const { return neighbor_; }
  /// neighbor_facet() of every half-facet, in the order of neighbors()
  const std::vector<std::int8_t>& neighbor_facets() const { return neighbor_facet_; }

  static bool is_boundary(Index n) { return n == kBoundary; }
  static bool is_nonmanifold(Index n) { return n <= kNonManifoldBase; }
  /// All half-facets (s*(K+1)+f) sharing non-manifold facet number `fan`.
  std::span<const HalfFacet> fan(Index fan) const {
    return {&fan_half_facets_[fan_offsets_[fan]],
            size_t(fan_offsets_[fan + 1] - fan_offsets_[fan])};
  }
  Index num_nonmanifold_facets() const {
    return fan_offsets_.empty() ? 0 : Index(fan_offsets_.size() - 1);
  }
  Index num_boundary_facets() const { return nBoundary_; }
  /// Simplices removed by welding (collapsed); 0 when welding was off.
  Index num_collapsed_simplices() const { return nCollapsed_; }
  /// Vertices merged away by welding.
  Index num_welded_vertices() const { return nWelded_; }

  const std::vector<float>& vertex_colors() const { return vertex_colors_; }
  const std::vector<float>& simplex_colors() const { return simplex_colors_; }
  const std::string& name() const { return name_; }

  /// Back to raw data (for writers).
  MeshData to_data() const;

  /// Bytes held by the walking structure (positions, simplices, adjacency).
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
std::vector<std::string> validate(const SimplicialComplex& c);

/// default_weld_tolerance() for a complex built without welding (of its data, which the
/// build left unchanged).
double default_weld_tolerance(const SimplicialComplex& c);

/// How many vertices welding `c` at distance `tol` would merge away: build() with weld and
/// this tolerance reports the same as num_welded_vertices(), but nothing is built. O(V) time
/// and memory for vertices spread over space (they are sorted along a direction, not hashed).
/// \pre c was built without welding
Index count_weld_merges(const SimplicialComplex& c, double tol);

}  // namespace sw
