#pragma once
/// \file surface.hpp
/// Straightest geodesics on triangulated surfaces (K = 2) with vertices in R^N (paper §3).
///
/// The engine works intrinsically: every face gets a 2D layout once (WalkMesh), a walk is a
/// point (face, barycentric) plus a unit 2D direction in that face's layout, and crossing an
/// edge maps the direction into the neighbour's layout through the shared edge (its two
/// vertices identify the edge in both faces, so reflections of non-orientable surfaces come
/// for free). This is exactly the paper's "clip, rotate, repeat" of Figure 5 with the hinge
/// rotation (Eq. (1)) expressed in 2D: a step costs O(edges crossed), independent of the mesh
/// size, and the vertex array is never rotated. The view frame (the accumulated hinge
/// rotations, §3) is only computed when asked for (frames.hpp, FrameTracker).
///
/// Vertices: a path that reaches a vertex (within tol::kVertexHit × edge length along the
/// edge it would cross) continues by the Polthier–Schmies straightest rule: the outgoing
/// direction leaves half the vertex's total angle θ on each side (cones θ < 2π and saddles
/// θ > 2π alike). Boundary vertices stop the walk (reason `boundary`).
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/walk/face_record.hpp>
#include <spacewalk/walk/vocabulary.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sw::walk {

/// A point on a surface: face index and barycentric coordinates (sum 1, each in [0,1]).
struct SurfacePoint {
  Index face = 0;                               ///< the face (a simplex of the surface)
  Vec3 bary = Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3);  ///< barycentrics of its local vertices 0, 1, 2
};

/// The same point as a SimplexPoint (the vocabulary of every K).
/// \param p  a point of a surface
/// \return the same face and barycentrics
inline SimplexPoint simplex_point(const SurfacePoint& p) {
  return SimplexPoint{p.face, Barycentric(p.bary)};
}
/// A SimplexPoint of a surface as a SurfacePoint.
/// \pre p.bary has 3 coordinates
/// \param p  a point of a surface's simplex
/// \return the same simplex and barycentrics
inline SurfacePoint surface_point(const SimplexPoint& p) {
  return SurfacePoint{p.simplex, Vec3(p.bary[0], p.bary[1], p.bary[2])};
}

/// What a walk does on a boundary edge: stop there (default) or reflect like a billiard.
enum class BoundaryPolicy { kStop, kReflect };
/// What a walk does on a non-manifold edge (3+ faces): continue into the face that bends
/// least (largest cos of the hinge angle; ties by lowest face index), or stop.
enum class NonManifoldPolicy { kLeastBend, kStop };

/// Relative tolerance below which a direction counts as running along an edge (|sin| of the
/// angle between them): it slides along the edge instead of crossing it at its start.
inline constexpr double kAlongEdge = 1e-13;

/// Per-mesh precomputation: the intrinsic 2D layout of every face over the SimplicialComplex's
/// connectivity, packed with what a plain edge crossing reads into one 40-byte record per
/// face. Layout of face (v0, v1, v2): v0 = (0,0), v1 = (l, 0), v2 = (x2, y2) with
/// y2 > 0. The ambient basis of a face is e_x = (v1−v0)/l, e_y = (v2 − v0 − x2 e_x)/y2
/// (computed on demand).
class WalkMesh {
 public:
  /// The engine's per-face record (face_record.hpp), read-only.
  using Record = FaceRecord;

  /// \param mesh  a surface; must outlive the WalkMesh
  /// \throw MeshError if mesh.simplex_dimension() != 2
  explicit WalkMesh(const SimplicialComplex& mesh);

  /// \return the surface laid out
  const SimplicialComplex& mesh() const { return *mesh_; }
  /// \return N, the ambient dimension
  int dimension() const { return mesh_->ambient_dimension(); }
  /// \return the number of faces
  Index num_faces() const { return mesh_->num_simplices(); }

  /// Layout position of local vertex i of face f.
  /// \param f  a face
  /// \param i  a local vertex, 0..2
  /// \return (0, 0), (l, 0) or (x2, y2)
  Vec2 layout(Index f, int i) const {
    const Record& l = rec_[size_t(f)];
    return i == 0 ? Vec2(0, 0) : i == 1 ? Vec2(l.l, 0) : Vec2(l.x2, l.y2);
  }
  /// True when the face has (relative) zero area: walks entering it stop as `degenerate`.
  /// \param f  a face
  /// \return whether it is degenerate
  bool degenerate(Index f) const { return rec_[size_t(f)].y2 <= 0; }
  /// The inner-loop record of face f (for the engine and the frame tracker).
  /// \param f  a face
  /// \return its record
  const Record& record(Index f) const { return rec_[size_t(f)]; }
  /// All records, indexed by face.
  /// \return the first of num_faces() records
  const Record* records() const { return rec_.data(); }
  /// Ambient orthonormal basis (N×2, columns e_x, e_y) of face f's layout.
  /// \param f  a face
  /// \return N×2, orthonormal columns
  Mat face_basis(Index f) const;
  /// Ambient vector of a layout vector of face f (O(N)).
  /// \param f  a face
  /// \param v  a vector in f's layout
  /// \return v_x e_x + v_y e_y in R^N
  Vec lift(Index f, const Vec2& v) const;
  /// Ambient point of a surface point (O(N)).
  /// \param p  a point of the surface
  /// \return its N coordinates (the barycentric combination of the face's vertices)
  Vec point(const SurfacePoint& p) const;
  /// The same point written to out[0..N) (no allocation).
  /// \param p    a point of the surface
  /// \param out  receives its N coordinates
  void point_into(const SurfacePoint& p, double* out) const;
  /// Layout point of barycentric coordinates in face f.
  /// \param f     a face
  /// \param bary  barycentrics in f
  /// \return the point in f's layout
  Vec2 layout_point(Index f, const Vec3& bary) const;
  /// Barycentric derivative of a layout direction (sums to 0).
  /// \param f  a face
  /// \param d  a direction in f's layout
  /// \return the change of the barycentrics per unit of d
  Vec3 bary_direction(Index f, const Vec2& d) const;
  /// Project an ambient direction onto face f's plane, in layout coordinates (not normalised).
  /// \param f        a face
  /// \param ambient  a vector of R^N
  /// \return its components along e_x and e_y
  Vec2 project(Index f, const Vec& ambient) const;
  /// Direction at angle `radians` from the face's first edge (v0→v1) towards v2.
  /// \param radians  the angle, counter-clockwise in the layout
  /// \return the unit vector (cos, sin)
  static Vec2 direction_at_angle(double radians);
  /// Interior angle of face f at local vertex i.
  /// \param f  a face
  /// \param i  a local vertex, 0..2
  /// \return the angle in radians
  double corner_angle(Index f, int i) const;
  /// Unit outward normal (layout) of the edge opposite local vertex i.
  /// \param f  a face
  /// \param i  the local vertex opposite the edge
  /// \return the unit normal in f's layout, pointing out of f
  Vec2 edge_outward(Index f, int i) const;
  /// Bytes used by the precomputation (the records; the complex is counted separately).
  /// \return the records' bytes
  size_t memory_bytes() const { return rec_.capacity() * sizeof(Record); }

 private:
  const SimplicialComplex* mesh_;
  std::vector<Record> rec_;
};

/// Renormalise barycentrics (clamp negatives, divide by the sum).
/// \throw ArgumentError if all are <= 0 or non-finite
/// \param b  barycentrics, not necessarily normalised
/// \return them, each >= 0, summing to 1
Vec3 normalized_bary(const Vec3& b);

/// Events reported to an observer while walking (for view frames, path recording).
struct WalkObserver {
  /// Observers are owned by their callers and may be deleted through this base.
  virtual ~WalkObserver() = default;
  /// The walk crosses from face f (edge opposite local vertex i) into face g (edge opposite
  /// local vertex j), at barycentrics `at` of face g. Also called for every edge of a vertex
  /// fan traversed by the straightest rule (then `at` is the vertex).
  /// \param f   the face left
  /// \param i   the local vertex of f opposite the edge crossed
  /// \param g   the face entered
  /// \param j   the local vertex of g opposite the same edge
  /// \param at  barycentrics of the crossing point in g
  virtual void crossed(Index f, int i, Index g, int j, const Vec3& at) {}
  /// A segment of the path ends at `p` (crossing point, vertex, reflection, or end).
  /// \param p  the point reached
  virtual void reached(const SurfacePoint& p) {}
  /// The straightest rule is about to turn around a vertex: the path arrives in face f with
  /// layout direction `in` (called before the fan's crossed() events).
  /// \param f   the face the path arrives in
  /// \param in  the arriving direction, in f's layout
  virtual void vertex_entered(Index f, const Vec2& in) {}
  /// ... and leaves it into face g with layout direction `out` (after them).
  /// \param g    the face the path leaves into
  /// \param out  the leaving direction, in g's layout
  virtual void vertex_left(Index g, const Vec2& out) {}
  /// False when crossed() is not needed (a path recorder without frames): walk() then keeps
  /// its fast loop for plain crossings and reports only reached(), with `p` the crossing
  /// point in the face being left (`trace` and `family` record paths).
  /// \return whether crossed() must be called at plain crossings
  virtual bool wants_crossings() const { return true; }
};

/// Options of trace_geodesic (the engine itself; frames are an observer, see frames.hpp).
struct WalkOptions {
  BoundaryPolicy boundary = BoundaryPolicy::kStop;  ///< stop or reflect at a boundary edge
  NonManifoldPolicy non_manifold =
      NonManifoldPolicy::kLeastBend;  ///< least-bend or stop at a non-manifold edge
  /// Upper bound on edge crossings of one walk (a guard against pathological meshes).
  long long max_crossings = 2'000'000'000LL;
};

/// State of a walk: where, which way, and the parallel-transported reference vector used
/// for the holonomy readout. Copyable (undo = keep a copy).
struct WalkState {
  SurfacePoint at;              ///< the point reached
  Vec2 direction = Vec2(1, 0);  ///< unit, in the layout of at.face
  Vec2 reference = Vec2(1, 0);  ///< transported vector (unit), same layout
};

/// Counters of a walk.
struct WalkStats {
  double walked = 0;                         ///< arc length walked
  long long crossings = 0;                   ///< edges crossed (vertex fans count each edge)
  long long vertex_hits = 0;                 ///< vertices passed by the straightest rule
  long long reflections = 0;                 ///< boundary reflections
  long long non_manifold_crossings = 0;      ///< least-bend choices made
  std::vector<VertexHit> hits;               ///< first 1000 vertex hits (details)
  StopReason stopped = StopReason::kLength;  ///< why the last walk ended
};

/// Walk `length` along the straightest geodesic from `state` (updated in place).
/// \param wm        precomputed mesh
/// \param state     start; on return the end (direction = the transported direction)
/// \param length    arc length to walk (>= 0)
/// \param opt       policies
/// \param observer  optional event sink (plain crossings take the fast loop unless it
///                  wants_crossings())
/// \param stats     counters, accumulated (not reset)
/// \pre state.direction is a unit vector in state.at.face's layout
void walk(const WalkMesh& wm, WalkState& state, double length, const WalkOptions& opt,
          WalkObserver* observer, WalkStats& stats);

/// Signed angle from a to b (2D), in (−π, π].
/// \param a  the first vector (need not be unit)
/// \param b  the second vector (need not be unit)
/// \return the angle in radians, positive counter-clockwise
double signed_angle(const Vec2& a, const Vec2& b);

}  // namespace sw::walk
