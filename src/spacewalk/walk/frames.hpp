#pragma once
/// \file frames.hpp
/// The view frame of a surface walk (paper §3–§5): maximal projection of the current facet
/// (or, in smooth mode, of the interpolated tangent plane of §4), the three N-dimensional
/// alternatives of §3 (Figure 7), animation of each transition, walk/push and screen/treadmill.
///
/// How the three N-D alternatives differ. All three end in the SAME frame: the new facet in
/// the x–y plane with the crossed edge fixed and the new facet's normal B̂ → Â (so the
/// controller direction is continuous on screen), and both facets of the crossed edge (the
/// winged edge's 3-space) inside x–y–z; they rotate only inside span(Â, ẑ, ŵ), the 4-space of
/// the five vertices of Figure 7 with the edge (ŵ = the Gram–Schmidt residue of B̂ against x̂,
/// ŷ, ẑ). They differ in the PATH from old frame to new, i.e. what an animation shows (staged:
/// one plane after the other, FrameTransition::staged):
///  1. `z_w_first`: rotate B̂'s out-of-screen part in the z–ŵ plane onto s ẑ (the old facet
///     stays on screen; the new facet swings into the projection volume), then the hinge
///     rotation of Eq. (1) in span(Â, ẑ).
///  2. `hinge_first`: the hinge rotation of Eq. (1) in span(Â, B̂) first (the new facet lands
///     on screen at once while the old one swings out of the projection volume into ŵ), then a
///     rotation that fixes the screen plane and brings the old facet back: the paper says
///     "x–w"; the plane that works is span(ẑ, ŵ) (a rotation involving x̂ would move the new
///     facet off the screen).
///  3. `geodesic`: the single constant-speed geodesic of SO(N) from the old frame to the new
///     one (invariant planes of the relative rotation).
/// Flat hinges (the bend's sine within tol::flat_hinge_tolerance of the two faces) turn
/// nothing (§3: "no rotation takes place"); s = sign(b_z), +1 where b_z is within that
/// tolerance (docs/walk.md).
/// In R^3 there is no ŵ and all three are the hinge rotation.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/surface.hpp>

#include <vector>

namespace sw::walk {

class VertexFrames;

/// Which plane the frame keeps in x–y: the facet (§3), the interpolated tangent plane (§4,
/// minimal rotation), or the slerp-interpolated vertex frame (§4, vertex_frames.hpp).
enum class FrameMode { kFacet, kSmooth, kFrames };
/// The N-D alternatives of §3 (numbered as in the paper and the CLI's --strategy).
enum class NdStrategy { kZWFirst = 1, kHingeFirst = 2, kGeodesic = 3 };
/// Walk forward (P moves with the controller) or push the manifold (P moves against it), §5.
enum class Control { kWalk, kPush };

/// The frame transition for crossing from face f (edge opposite local i) into face g (edge
/// opposite local j), starting from `frame` in which f lies in the x–y plane: `after` is the
/// common target of every alternative, `path` the alternative's route to it (empty for a
/// flat hinge, which leaves `after` equal to `frame`).
/// \param with_path  false: skip computing `path` where it is not needed for `after` (the
///                   geodesic strategy's Schur decomposition), when no animation is wanted
/// \pre frame orthonormal, f in its x–y plane
/// \param wm        the surface
/// \param frame     the view rotation (N×N, rows x, y, z, …) before the crossing
/// \param f         the face left
/// \param i         the local vertex of f opposite the edge crossed
/// \param g         the face entered
/// \param j         the local vertex of g opposite that edge
/// \param strategy  the N-D alternative whose route `path` holds
/// \return before = frame, after, and the route (see FrameTransition)
FrameTransition facet_transition(const WalkMesh& wm, const Mat& frame, Index f, int i, Index g,
                                 int j, NdStrategy strategy, bool with_path = true);

/// Maximal-projection frame of a face: rows e_x (first edge), e_y (towards the third vertex),
/// then the completion (R^3: the normal e_x × e_y; R^N: Gram–Schmidt of the axes, det +1).
/// \param wm    the surface
/// \param face  a face
/// \return the N×N frame (orthonormal rows, det +1) with the face in its x–y plane
Mat face_frame(const WalkMesh& wm, Index face);

/// Complete an orthonormal N×2 basis (columns) to an N×N frame with those as rows x, y,
/// det +1.
/// \param plane  N×2, orthonormal columns
/// \return N×N, orthonormal rows, the first two the columns of `plane`
Mat complete_frame(const Mat& plane);

/// TangentField::plane_at accepts a subspace-iteration plane when the Davis–Kahan bound on
/// the sine of its angle to the exact top-2 eigenspace is at most this (far below the 1e-12
/// agreement promised against the plain eigen-solve) ...
inline constexpr double kPlaneIterationTol = 1e-14;
/// ... within this many sweeps (else it solves the eigenproblem).
inline constexpr int kPlaneIterationSweeps = 8;

/// Per-vertex tangent planes for smooth control (§4), interpolated across faces.
/// R^3: plane ⟂ angle-weighted vertex normal (face normals sign-aligned, so inconsistent
/// winding and one-sided surfaces still work). R^N: angle-weighted average of the incident
/// face-plane projectors, top two eigenvectors. Inside a face the plane at barycentrics b is
/// the top two eigenvectors of Σ b_i T_i T_iᵀ (continuous across edges, as it only uses the
/// edge's two vertices there).
///
/// How plane_at solves that eigenproblem without an N×N dynamic solve: with
/// B = [√b_0 T_0, √b_1 T_1, √b_2 T_2] (N×6), Σ b_i T_i T_iᵀ = B Bᵀ, whose eigenvectors of
/// nonzero eigenvalue are B y / |B y| for the eigenvectors y of the 6×6 Gram matrix BᵀB (same
/// eigenvalues). N = 3 solves the 3×3 matrix itself, 4 ≤ N ≤ 6 the N×N one in fixed-capacity
/// storage (no larger than 6×6), N > 6 the 6×6 Gram matrix: no heap allocation for any N.
/// The plane is unique when λ_2 > λ_3 (the usual case); only its span is used downstream.
/// For N ≥ 4 a few sweeps of subspace iteration usually come first (O(N) each; see
/// kPlaneIterationTol), the eigenproblem only when they cannot certify their answer.
class TangentField {
 public:
  /// Compute every vertex's tangent plane.
  /// \param wm  the surface (must outlive this object)
  explicit TangentField(const WalkMesh& wm);
  /// Orthonormal basis (N×2) of the vertex's tangent plane.
  /// \param v  a vertex of the surface
  /// \return N×2, orthonormal columns
  Mat vertex_plane(Index v) const;
  /// Orthonormal basis (N×2) of the interpolated tangent plane at p.
  /// \param p  a point of the surface
  /// \return N×2, orthonormal columns
  Mat plane_at(const SurfacePoint& p) const;
  /// The same, written into `out` (no allocation).
  /// \pre out is N×2 (N = the mesh's dimension)
  /// \param p    a point of the surface
  /// \param out  receives the N×2 basis
  void plane_at(const SurfacePoint& p, Eigen::Ref<Mat> out) const;

 private:
  const WalkMesh* wm_;
  int n_;
  std::vector<double> basis_;  // 2N per vertex
};

/// Follows a walk and keeps the view frame (WalkObserver): facet mode applies
/// facet_transition at every crossing and keeps the screen heading through vertices; smooth mode
/// applies the minimal rotation taking the interpolated tangent plane at each new path point into
/// x–y (Eq. (1) with tangent planes); vertex-frame mode shows the interpolated vertex frame at
/// each new path point, aligned with the previous view (align_view, vertex_frames.hpp).
/// Re-orthonormalises per rotation.hpp's policy.
class FrameTracker : public WalkObserver {
 public:
  /// \param tangents  required for smooth mode
  /// \param frames    required for vertex-frame mode (a surface's VertexFrames)
  /// \throw ArgumentError if the mode's field is missing or the frame's dimension is wrong
  /// \param wm        the surface (must outlive this object)
  /// \param start     the view frame at the walk's start (the start face in its x–y plane)
  /// \param mode      facet, smooth or vertex frames
  /// \param strategy  the N-D alternative of facet mode
  FrameTracker(const WalkMesh& wm, ViewFrame start, FrameMode mode, NdStrategy strategy,
               const TangentField* tangents = nullptr, const VertexFrames* frames = nullptr);
  void crossed(Index f, int i, Index g, int j, const Vec3& at) override;
  void reached(const SurfacePoint& p) override;
  /// Facet mode: after the fan of a vertex, turn the frame about the gaze so the outgoing
  /// direction shows where the incoming one did (the fan's unfolding always runs one way
  /// round, which would turn a straight drag at every cone or saddle vertex); the facet
  /// stays in x–y, so the maximal projection is unchanged.
  /// \param f   the face the path arrives in
  /// \param in  the arriving direction, in f's layout
  void vertex_entered(Index f, const Vec2& in) override;
  void vertex_left(Index g, const Vec2& out) override;

  /// \return the view frame now
  const ViewFrame& frame() const { return frame_; }
  /// \return the mode it follows the walk in
  FrameMode mode() const { return mode_; }
  /// \return the N-D alternative of facet mode
  NdStrategy strategy() const { return strategy_; }
  /// Start following a new walk from `start` (keeps the storage and the re-orthonormalisation
  /// count, so a long interactive walk re-orthonormalises every kReorthonormalizeEvery
  /// rotations however it is cut into steps); drops kept transitions and frames.
  /// \throw ArgumentError if the dimension differs
  /// \param start  the view frame at the new walk's start
  void restart(const ViewFrame& start);
  /// Keep every transition (for animation) / the frame after every crossing.
  /// \param on  keep (true) or stop keeping (false)
  void record_transitions(bool on) { keep_transitions_ = on; }
  /// Keep the view rotation after every crossing.
  /// \param on  keep (true) or stop keeping (false)
  void record_frames(bool on) { keep_frames_ = on; }
  /// \return the transitions kept since the last restart(), in order (the caller may move them
  ///         out)
  std::vector<FrameTransition>& transitions() { return transitions_; }
  /// \return the rotations kept since the last restart(), in order (the caller may move them out)
  std::vector<Mat>& frames() { return frames_; }

 private:
  /// facet_transition's `after` for N ≥ 4, computed in the scratch below (no allocation once
  /// it is sized; the same arithmetic, so the same frame).
  /// \return false for a flat hinge (the frame untouched)
  bool transition_in_place(Index f, int i, Index g, int j);
  /// After a re-orthonormalisation: turn face g, tilted by round-off, back into x–y.
  void level_facet(Index g);
  /// out ← frame · (the ambient lift of layout vector v of face f), as facet_transition.
  void view_of_lift(Index f, const Vec2& v, Vec& out);

  const WalkMesh* wm_;
  ViewFrame frame_;
  FrameMode mode_;
  NdStrategy strategy_;
  const TangentField* tangents_;
  const VertexFrames* vframes_;
  Mat scratch_;  ///< vertex-frame mode: the interpolated frame
  int since_ = 0;
  Vec2 vertex_in_ = Vec2::Zero();  ///< screen direction on entering the current vertex
  bool keep_transitions_ = false, keep_frames_ = false;
  std::vector<FrameTransition> transitions_;
  std::vector<Mat> frames_;
  struct Scratch {  // reused by every crossing (sized on the first); not part of the state
    Mat basis, plane;
    Vec lifted, a, b, side, u[2], v[2];
    double angle[2] = {0, 0};
  } w_;
};

/// Sign of the controller for walk (+1) or push (−1), §5.
/// \param c  walk or push
/// \return +1 or −1
inline double control_sign(Control c) {
  return c == Control::kWalk ? 1.0 : -1.0;
}

}  // namespace sw::walk
