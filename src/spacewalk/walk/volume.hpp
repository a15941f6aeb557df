#pragma once
/// \file volume.hpp
/// Walking a 3-manifold (K = 3 complex: tetrahedra with vertices in R^N, N >= 3), Hanson &
/// Ma §3 (remark on K-manifolds) and §5 ("three-manifolds and wands"). The walker lives in a
/// tetrahedron with a 3D direction (a 3-DOF controller); it moves on straight lines inside
/// each tetrahedron and, crossing a triangular facet, unfolds the next tetrahedron by the
/// hinge rotation of Eq. (1) one dimension up: the rotation in the plane of the two unit
/// vectors Â (old tetrahedron) and B̂ (new one) perpendicular to the shared triangle.
///
/// Frame (rows of sw::ViewFrame::rotation), an insider's view:
///  - rows 0,1,2 (x, y, z) span the current tetrahedron's 3-space (the projection volume *is*
///    the local neighbourhood); the controller direction keeps its view coordinates across
///    facets;
///  - N >= 4: row 3 (w) takes the bending direction ŵ ∝ Â − (Â·B̂)B̂ of the facet just crossed,
///    so the winged facet (both tetrahedra, a 4-space) lies in x,y,z,w;
///  - N >= 5: following the paper's remark that K-manifolds need (K+2)-dimensional subspaces,
///    row 4 takes the component of the *previous* winged facet's bending direction ŵ_prev
///    orthogonal to span(x,y,z,w): the two consecutive winged facets (a 5-space, the 3-manifold
///    analogue of the Frenet binormal / the surface walker's 4-simplex) lie in rows 0..4;
///  - rows 5…: hidden, changed only by the rotations above (minimal, continuous).
/// Each alignment is a plane rotation among the hidden rows, so rows 0..2 are untouched.
///
/// Special points (the paper assumes they never happen; ours must):
///  - **edge hits** (two barycentrics vanish): the neighbourhood of an edge is a product of the
///    edge line with a 2D cone of total dihedral angle Θ (2π when flat). Straightest rule:
///    keep the component along the edge and apply the Polthier–Schmies rule in the
///    cross-section — leave with Θ/2 of dihedral angle on each side. Unique, symmetric, and
///    exactly straight where the complex is flat (Θ = 2π). Edges on the boundary (open fan) or
///    in a non-manifold fan stop the walk.
///  - **vertex hits** (three barycentrics vanish): equal solid-angle splits are not unique, so
///    we use the *tangent-space rule*: project the incoming direction onto the vertex tangent
///    3-space T_v (top three eigenvectors of the sum of the star's tetrahedron projectors; all
///    of R^3 when N = 3) and leave into the tetrahedron of the star whose projected cone
///    contains it, along the direction projecting onto it. It is equivariant under every
///    isometry of the star that fixes the incoming direction (so symmetric configurations
///    leave symmetrically), and exactly straight where the star is flat.
/// At edge and vertex hits rows 0..2 are carried to the new tetrahedron by the same map that
/// carries the direction (cross-section rotation / T_v lift), hidden rows by Gram–Schmidt.
///
/// Cost: per-tetrahedron orthonormal bases and barycentric maps are precomputed once
/// (VolumeWalker's constructor); a step costs O(events × N²), independent of the mesh size.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/point_array.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/walk/cancel.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/vocabulary.hpp>

#include <string>
#include <vector>

namespace sw::walk {

/// A facet is not being approached when its barycentric rate is above −kExitRate × (largest
/// |rate|): directions tangent to a facet (to round-off) slide along it instead of
/// ping-ponging across it.
inline constexpr double kExitRate = 1e-12;
/// Consecutive zero-length events (crossings at the same point) allowed before "degenerate".
inline constexpr int kMaxStalls = 64;

/// Options of VolumeWalker::advance().
struct VolumeWalkOptions {
  bool record_path = true;     ///< the point of every event (facet, edge, vertex)
  bool record_frames = false;  ///< the frame after every event
  bool align_hidden = true;    ///< N >= 4: the w (and fifth-axis) alignment described above
  long long max_crossings = (1LL << 62);  ///< stop (kMaxCrossings) after this many facet crossings
  /// Looked at every kCancelEvery facets crossed (advance() throws Cancelled when it is set).
  const Cancel* cancel = nullptr;
};

/// Start: tetrahedron `tet`, barycentrics (renormalised; each >= 0 up to round-off), and an
/// ambient direction projected onto the tetrahedron's 3-space ("T:b0,b1,b2,b3").
struct VolumeStart {
  Index tet = 0;                            ///< the start tetrahedron
  Vec4 barycentric = Vec4::Constant(0.25);  ///< its barycentrics at the start point
  Vec direction;  ///< the start direction in R^N (projected onto the tetrahedron's 3-space)
};

/// The walker's state; advance() continues from it (a viewer steps it repeatedly).
struct VolumeState {
  Index tet = 0;    ///< the tetrahedron P lies in
  Vec4 bary;        ///< P's barycentrics in it
  Vec direction;    ///< ambient unit vector in the tetrahedron's 3-space
  ViewFrame frame;  ///< the view frame (origin = P; the tetrahedron in its x–y–z space)
  Vec prev_w;       ///< bending direction of the last winged facet (empty or zero: none yet)
  int rotations_since = 0;  ///< rotations since the frame was last re-orthonormalised
};

/// What happened at a path point (the vocabulary's PathEvent).
using VolumeEvent = PathEvent;

/// What a 3-manifold walk reports: the walk result of every K (vocabulary.hpp) with
/// simplex_dimension 3; start / end are tetrahedra and 4 barycentrics; crossings are the
/// facets crossed (plus the facets passed at edge / vertex hits), edge_hits and vertex_hits
/// the special points passed; path.events the kind of each path point after the start
/// (record_path); the frame is always computed (start_frame, frame; origin = P).
using VolumeWalkResult = WalkResult;

/// Vectors advance() reuses from one call to the next (sized on the first), so a warm
/// interactive step allocates nothing; not part of the walker's state. Its vectors have no
/// meaning between calls, so they are left out of this reference.
struct VolumeScratch {
  /// \cond
  Vec a, b, d, w, x, r, t, fa, fb, hu, hv, empty;
  /// \endcond
};

/// The walker of 3-manifolds (K = 3) in R^N (N >= 3): straight lines through tetrahedra,
/// the frame kept by the facet transitions of §3 and the edge and vertex rules.
class VolumeWalker {
 public:
  /// Precompute per-tetrahedron bases and barycentric maps: O(T N).
  /// \throw ArgumentError if the complex is not a 3-manifold complex (K = 3, N >= 3)
  /// \param c  the 3-manifold (must outlive the walker)
  explicit VolumeWalker(const SimplicialComplex& c);

  /// \throw ArgumentError: tetrahedron out of range or degenerate, bad barycentrics, a
  ///        direction of the wrong size or with no component in the tetrahedron
  /// Place a walk.
  /// \param s  tetrahedron, barycentrics and direction
  /// \return the state at the start, with its maximal-projection view frame
  VolumeState start(const VolumeStart& s) const;

  /// Walk `length` (>= 0; the 3D direction carries the sense) from `state`, updating it.
  /// \param state   where the walk is; updated to where it ends
  /// \param length  the length to walk
  /// \param opts    what to record, the crossing limit, cancellation
  /// \return the walk from the old state to the new
  /// \throw ArgumentError for a negative or non-finite length
  VolumeWalkResult advance(VolumeState& state, double length,
                           const VolumeWalkOptions& opts = {}) const;
  /// The same into `out`, reusing its storage and `work`'s: a step of a similar number of
  /// events as the ones before allocates nothing (facet crossings; an edge or vertex hit
  /// builds its fan or star).
  /// \param transitions  if non-null, cleared and given one FrameTransition per event, for
  ///        animation: a facet crossing's hinge (Eq. (1) in the plane of Â and B̂) and then
  ///        its hidden-axis alignments, staged, pivoting on the crossing point of the shared
  ///        triangle (every plane is orthogonal to that triangle, so it stays fixed on
  ///        screen); an edge or vertex hit's frame change as the SO(N) geodesic about the hit
  ///        point (recording allocates)
  /// \throw ArgumentError for a negative or non-finite length
  /// \param state   where the walk is; updated to where it ends
  /// \param length  the length to walk (>= 0)
  /// \param opts    what to record, the crossing limit, cancellation
  /// \param out     receives the result; every field is rewritten
  /// \param work    the working vectors, kept by the caller
  void advance(VolumeState& state, double length, const VolumeWalkOptions& opts,
               VolumeWalkResult& out, VolumeScratch& work,
               std::vector<FrameTransition>* transitions = nullptr) const;

  /// start() + advance().
  /// \param s       where to start
  /// \param length  the length to walk (>= 0)
  /// \param opts    what to record, the crossing limit, cancellation
  /// \return the walk
  /// \throw ArgumentError as start() and advance()
  VolumeWalkResult walk(const VolumeStart& s, double length,
                        const VolumeWalkOptions& opts = {}) const;

  /// Orthonormal basis (N×3 columns) of tetrahedron t's 3-space.
  /// \param t  a tetrahedron
  /// \return a read-only view of the N×3 basis
  Eigen::Map<const Mat> basis(Index t) const;
  /// Point of barycentrics b in tetrahedron t.
  /// \param t  a tetrahedron
  /// \param b  barycentrics in it
  /// \return the point in R^N
  Vec point(Index t, const Vec4& b) const;
  /// The same into `out` (resized to N).
  /// \param t    a tetrahedron
  /// \param b    barycentrics in it
  /// \param out  receives the point
  void point_into(Index t, const Vec4& b, Vec& out) const;
  /// Outward unit normal (ambient, in t's 3-space) of the facet opposite local vertex f.
  /// \param t  a tetrahedron
  /// \param f  the local vertex opposite the facet
  /// \return the unit normal in R^N
  Vec outward_normal(Index t, int f) const;
  /// \param t  a tetrahedron
  /// \return whether it has (relative) zero volume: a walk entering it stops as degenerate
  bool degenerate(Index t) const { return degenerate_[t] != 0; }
  /// \return the 3-manifold walked
  const SimplicialComplex& complex() const { return *c_; }

 private:
  Vec4 rates(Index t, const Vec& d) const;  ///< barycentric rate of ambient direction d
  void outward_normal_into(Index t, int f, Vec& n) const;
  /// tol::flat_hinge_tolerance of the facet shared by tetrahedron t (opposite local f) and nb
  /// (opposite local g).
  double flat_tolerance(Index t, int f, Index nb, int g) const;
  /// \param t  if non-null, receives before and the planes in view coordinates (staged)
  void cross_facet(VolumeState& s, int f, Index nb, int g, const VolumeWalkOptions& o,
                   VolumeScratch& w, FrameTransition* t) const;
  /// Edge rule; returns false (and sets *why) when the walk must stop.
  bool edge_hit(VolumeState& s, const int zero[2], StopReason* why) const;
  bool vertex_hit(VolumeState& s, int local_v, StopReason* why) const;
  void carry_hidden_rows(Mat& f, const Mat& old) const;

  const SimplicialComplex* c_;
  int N_;
  std::vector<double> basis_;  ///< N×3 per tet, column-major
  std::vector<double> binv_;   ///< 3×3 per tet: local coords → (b1,b2,b3) rates
  std::vector<char> degenerate_;
};

}  // namespace sw::walk
