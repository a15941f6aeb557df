#pragma once
/// \file vocabulary.hpp
/// The words every walker shares, for curves (K = 1), surfaces (K = 2) and 3-manifolds
/// (K = 3): a point of a simplex, the reason a walk stopped, the path a walk leaves and the
/// result it reports (the `spacewalk trace` JSON of every K, walk/result_json.hpp).
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/point_array.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sw::walk {

struct MeshRecord;

/// Why a walk stopped (every K).
enum class StopReason {
  kLength,        ///< walked the requested length
  kEndOfCurve,    ///< reached an end of an open curve (K = 1)
  kBoundary,      ///< reached a boundary facet (or a boundary vertex / edge with no way on)
  kNonManifold,   ///< reached a facet shared by 3 or more simplices, policy `stop`
  kDegenerate,    ///< a degenerate simplex ahead, or no progress possible
  kMaxCrossings,  ///< the walk's crossing limit was reached
};
/// "length", "end", "boundary", "non-manifold", "degenerate", "max-crossings" (the JSON
/// `stopped` values).
/// \param r  a reason
/// \return its word (a static string)
const char* to_string(StopReason r);

/// Barycentric coordinates of a point of a K-simplex (K + 1 numbers, K <= 3), in fixed
/// storage: a point is copied without allocating.
using Barycentric = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 4, 1>;

/// A point of a simplicial complex of any K: the simplex and its barycentrics.
struct SimplexPoint {
  Index simplex = 0;  ///< the simplex
  Barycentric bary;   ///< its K + 1 barycentric coordinates (sum 1)
};

/// What happened at a path point (recorded where the walker tells them apart: K = 3).
enum class PathEvent : char {
  kFacet = 'f',   ///< crossed a facet
  kEdge = 'e',    ///< passed an edge by the straightest rule
  kVertex = 'v',  ///< passed a vertex
  kStop = 's',    ///< stopped there (boundary, non-manifold, degenerate)
};

/// The path of one walk, for every K: the points in R^N (start, every crossing / vertex /
/// reflection / event point, end) and the simplex of each segment.
struct PathRecord {
  PointArray points;              ///< start, every crossing and event point, end (in R^N)
  std::vector<Index> simplices;   ///< simplex of segment k (points[k] → points[k+1])
  std::vector<PathEvent> events;  ///< kind of points[k+1], k < size() − 2 (K = 3; else empty)

  /// Number of points.
  /// \return points.size()
  size_t size() const { return points.size(); }
  /// \return whether no point is recorded
  bool empty() const { return points.empty(); }
  /// Point k (a view of the points' storage).
  /// \param k  the point's index, < size()
  /// \return a read-only view of point k
  PointArray::ConstPoint operator[](size_t k) const { return points[k]; }
  /// \return an iterator at the start point
  PointArray::const_iterator begin() const { return points.begin(); }
  /// \return an iterator past the end point
  PointArray::const_iterator end() const { return points.end(); }
};

/// One vertex a surface walk passed through by the straightest rule.
struct VertexHit {
  Index vertex = -1;       ///< the vertex
  double total_angle = 0;  ///< θ: sum of the corner angles around the vertex
  double left_angle = 0;   ///< angle between incoming and outgoing rays on one side (= θ/2)
  double right_angle = 0;  ///< on the other side (= θ − left)
};

/// What a walk of any K reports (trace_geodesic, CurveWalker::walk, VolumeWalker::advance);
/// the JSON of `spacewalk trace` is this, key for key (walk/result_json.hpp, README.md).
struct WalkResult {
  int dimension = 0;          ///< N, the ambient dimension
  int simplex_dimension = 0;  ///< K: 1 curve, 2 surface, 3 3-manifold
  /// Where the walk started and ended: simplex and K + 1 barycentrics (a curve's segment
  /// parameter t is bary[1], bary[0] = 1 − t).
  /// \var start
  /// where the walk started
  SimplexPoint start, end;  ///< where the walk ended
  /// \var start_point
  /// the start point in R^N
  Vec start_point, end_point;  ///< the end point in R^N
  /// \var start_direction
  /// unit tangent at the start in R^N (curves: ±T, the way walked)
  Vec start_direction,
      end_direction;            ///< unit tangent at the end in R^N (curves: ±T, the way walked)
  double length = 0;            ///< walked (signed for curves: negative = backwards)
  double requested_length = 0;  ///< as asked
  /// Facets crossed: curve vertices, surface edges (a vertex fan counts each of its edges),
  /// 3-manifold triangles (plus those passed at edge and vertex hits).
  long long crossings = 0;
  long long vertex_hits = 0;             ///< vertices passed by the straightest rule (K = 2, 3)
  long long edge_hits = 0;               ///< K = 3: edges passed by the cross-section rule
  long long reflections = 0;             ///< K = 2: boundary reflections
  long long non_manifold_crossings = 0;  ///< K = 2: least-bend choices at non-manifold edges
  long long branch_choices = 0;  ///< K = 1: non-manifold vertices passed by tangent continuity
  /// K = 1: Σ of the signed rotation angles at the vertices (CurveWalkResult, curve.hpp).
  double turning_angle = 0;
  /// K = 2, when the walk ends in its start face: signed angle (radians, in the start face's
  /// layout orientation) from the start direction to the parallel-transported start
  /// direction; by Gauss–Bonnet the enclosed angle deficit (mod 2π) for a closed loop.
  std::optional<double> holonomy_angle;
  StopReason stopped = StopReason::kLength;  ///< why the walk ended
  PathRecord path;                           ///< when recorded
  bool has_frame = false;                    ///< the view frames below were computed
  ViewFrame start_frame;        ///< view frame at the start (origin = start point; K = 1, 3)
  ViewFrame frame;              ///< view frame at the end (origin = end point)
  std::vector<Mat> frames;      ///< rotation after every crossing / event (when recorded)
  std::vector<VertexHit> hits;  ///< K = 2: details of the first 1000 vertex hits
  std::vector<Index> crossed_vertices;  ///< K = 1: the vertices crossed, in order
  /// K = 1: the settings walked with (echoed in the JSON): curve mode name, Frenet, N-D
  /// choice.
  std::string curve_mode;
  bool frenet = false;  ///< K = 1: whether the Frenet choice (§2) was used
  int nd_choice = 0;  ///< K = 1: the N-D choice (§2) walked with, 1–3 (CurveWalkOptions::nd_choice)
  /// The mesh walked (set by Walkable; the JSON's "mesh", mesh_record.hpp), or null.
  std::shared_ptr<const MeshRecord> mesh;
};

}  // namespace sw::walk
