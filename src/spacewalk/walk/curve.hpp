#pragma once
/// \file curve.hpp
/// Walking a curve (K = 1 complex: polyline segments with vertices in R^N, N >= 2), Hanson &
/// Ma §2. The walker keeps the *maximal projection*: the tangent at the interest point P lies
/// along the 1D screen line (frame row 0). Moving by arc length ‖dx‖ translates P along the
/// segment; at a polyline vertex the frame is rotated by cos θ = α̂·β̂ (α = P_edge − P,
/// β = P' − P_edge) and the walk continues with the remaining length (§2, Figure 2c).
///
/// Frame convention for curves (rows of sw::ViewFrame::rotation):
///  - row 0 (x): the screen line = the forward unit tangent T of the curve at P;
///  - row 1 (y): the second axis of the *projection plane* span(row 0, row 1) — for the 1D
///    screen of §2 this is the in-plane gaze direction; for the 2D-screen variant it is
///    screen y and the Frenet normal N lies along it;
///  - row 2 (z): the depth out of the projection plane (the gaze of a 2D screen; the
///    binormal B in the 2D-screen variant); rows 3…: hidden.
/// Every mode rotates the frame only (O(N²) per vertex, never the vertex array), rows stay
/// orthonormal (re-orthonormalised every walk::kReorthonormalizeEvery rotations).
///
/// "Forward" is the orientation the walk started with (segment's local vertex 0 → 1);
/// a negative length walks backwards along −T, and row 0 stays the forward tangent.
///
/// Every frame is right-handed (det +1): the start frame is made so and every vertex rotation
/// keeps it. For N = 2 this fixes row 1 = J·T (T turned by +90°): the Frenet normal and `up`
/// only choose a sign there, and both yield to the orientation.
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

/// How the tangent is brought onto the screen line at a vertex (§2, "Extension to 3D space
/// curves"), plus the 2D-screen variant used by the viewer.
enum class CurveMode {
  /// "2D tangent": the projection plane span(row0,row1) is fixed; walk the curve's
  /// projection onto it only (arc length of the projection), rotating inside that plane so
  /// that the *projected* tangent lies on the screen line.
  kTangent2D,
  /// "3D tangent, 2D adjustment" (Figure 3): rock P' into the projection plane by a rotation
  /// about the current segment's line (x2 − x1), then rotate in the projection plane.
  kTangent3DAdjust2D,
  /// "3D tangent, 3D adjustment": one rotation in the plane of (P, P_edge, P').
  kTangent3DAdjust3D,
  /// 2D-screen variant: T along screen x, the Frenet normal N along +screen y (osculating
  /// plane on screen), the binormal along the gaze (row 2); the rest hidden. For N = 2 row 1
  /// stays J·T (right-handed), so N lies along ±screen y.
  kScreen2D,
};

/// Parse "2d-tangent" | "3d-2d" | "3d-3d" | "screen-2d". \throw ArgumentError otherwise.
/// \param s  the word
/// \return the mode
CurveMode parse_curve_mode(const std::string& s);
/// The word of a curve mode (parse_curve_mode() reads it back).
/// \param m  the mode
/// \return "2d-tangent", "3d-2d", "3d-3d" or "screen-2d"
std::string to_string(CurveMode m);

/// Options of the curve walker.
struct CurveWalkOptions {
  CurveMode mode =
      CurveMode::kTangent3DAdjust3D;  ///< how the tangent comes back onto the screen line
  /// Frenet choice (§2): after aligning the tangent, use the free rotation about it so that
  /// the discrete Frenet normal (from the two segments at the vertex) lies in the projection
  /// plane span(row0, row1). Where the segments are collinear the previous normal is kept.
  /// Not available with Tangent2D (its projection plane is fixed). Screen2D implies it.
  bool frenet = false;
  /// N-D choice (§2 "N dimensions") for how the Frenet alignment is performed, all inside
  /// the 3-simplex x0..x3 (the subspace S = span(row0, row1, new tangent)):
  ///  1 = align the new tangent first (by `mode`), then rotate about it to put the previous
  ///      line back in the projection plane;
  ///  2 = rotate about the line containing P until the new line is in the projection plane,
  ///      then rotate in that plane (this *is* the 3d-2d adjustment);
  ///  3 = the geodesic rotation between the old frame and the choice-1 target frame (a
  ///      single plane rotation inside S: quaternion slerp in 3D, the same for any N).
  /// Ignored unless frenet (or Screen2D).
  int nd_choice = 1;
  bool record_path = true;                ///< path points (start, every vertex crossed, end)
  bool record_frames = false;             ///< the frame after every vertex crossing
  bool record_transitions = false;        ///< last_transitions(): one per crossing (animation)
  long long max_crossings = (1LL << 62);  ///< safety stop
  /// Looked at every kCancelEvery vertices crossed (walk() throws Cancelled when it is set).
  const Cancel* cancel = nullptr;
};

/// Where a walk starts: segment `segment` at parameter t ∈ [0,1] from its local vertex 0 to
/// local vertex 1 ("SEG:t"). The forward orientation is vertex 0 → vertex 1.
struct CurveStart {
  Index segment = 0;  ///< the start segment
  double t = 0.0;     ///< the parameter on it, 0 at local vertex 0, 1 at local vertex 1
  /// Optional ambient vector whose component orthogonal to the start tangent gives row 1 of
  /// the start frame (so span(T, up) is the projection plane; for N = 2 row 1 is J·T, which
  /// keeps the frame right-handed). Empty: the discrete Frenet
  /// normal ahead of the start (or, on a straight run, the coordinate axis most orthogonal to
  /// T).
  Vec up{};
  /// Tangent2D only, optional: N×2 matrix whose columns span the fixed projection plane (e.g.
  /// the x–y plane to walk a space curve's planar diagram). Row 0 starts as the normalised
  /// projection of the tangent, row 1 completes it with the orientation of (col 0, col 1).
  /// Empty: span(T, up-or-Frenet-normal).
  Mat plane{};
};

/// The rotation at one vertex, for animation with θ(t) = tθ (§2). The stages are plane
/// rotations in ambient coordinates applied to the frame rows one after another; for
/// nd_choice 3 it is the SO(N) geodesic instead.
struct CurveTransition {
  Index vertex = -1;                  ///< vertex crossed
  Mat before;                         ///< frame rows before the vertex
  Mat after;                          ///< frame rows after (= frame_at(1))
  std::vector<RotationPlane> stages;  ///< ambient planes, rows r ← G r, in order
  bool geodesic = false;              ///< nd_choice 3: interpolate by FrameGeodesic(before, after)
  /// Frame at t ∈ [0,1]: with m stages, stage k runs over t ∈ [k/m, (k+1)/m] with angle
  /// scaled linearly (θ(t) = tθ per stage); geodesic: constant-speed SO(N) geodesic.
  /// \param t  the parameter in [0, 1]
  /// \return the N×N frame, rows orthonormal
  Mat frame_at(double t) const;
};

/// What a curve walk reports: the walk result of every K (vocabulary.hpp) with
/// simplex_dimension 1; start / end are the segment and (1 − t, t); `length` is signed (in
/// the mode's metric); crossings are the vertices crossed (also listed in crossed_vertices);
/// branch_choices the non-manifold vertices passed by tangent continuity; the frame is
/// always computed (start_frame, frame; origin = P). turning_angle is Σ of the signed
/// rotation angles θ at the vertices, each measured in the projection plane before the vertex
/// (positive when the tangent turns towards +row1). For N = 2, where row 1 = J·T, that is the
/// change of the polar angle of the forward tangent T in the x–y plane, whatever the start:
/// +2π × the turning number around a closed curve walked forwards, −2π × it walked backwards
/// (T turns back).
using CurveWalkResult = WalkResult;

/// The curve walker. Holds the state (segment, parameter, orientation, frame) so a viewer
/// can step it incrementally; walk() continues from the current state.
class CurveWalker {
 public:
  /// \pre c.simplex_dimension() == 1
  /// \throw ArgumentError if the complex is not a curve, if nd_choice is not 1..3, or if
  ///        frenet is asked together with Tangent2D
  /// \param c     the curve (must outlive the walker)
  /// \param opts  mode, Frenet and N-D choices, what to record
  CurveWalker(const SimplicialComplex& c, CurveWalkOptions opts = {});

  /// Place the walker. \throw ArgumentError for a segment out of range, t outside [0,1]
  /// (beyond round-off), a zero-length start segment, or an `up` with no component
  /// orthogonal to the tangent.
  /// \param start  the segment, parameter and optional `up` / `plane`
  void reset(const CurveStart& start);

  /// Walk `length` (arc length in the mode's metric; negative = backwards) from the current
  /// state. O(vertices crossed × N²).
  /// \throw ArgumentError for a non-finite length
  /// \param length  the arc length to walk, signed
  /// \return the walk from the state before the call to the new state
  CurveWalkResult walk(double length);
  /// The same into `out`, reusing its storage: once `out` and the walker have been through
  /// one walk of a similar number of crossings, a walk allocates nothing (an interactive step).
  /// \throw ArgumentError for a non-finite length
  /// \param length  the arc length to walk, signed
  /// \param out     receives the result; every field is rewritten
  void walk(double length, CurveWalkResult& out);

  /// \return the view frame now (origin = P)
  const ViewFrame& frame() const { return frame_; }
  /// \return the segment P lies on
  Index segment() const { return seg_; }
  /// \return P's parameter on it, from local vertex 0 (0) to local vertex 1 (1)
  double parameter() const { return u_; }
  /// \return P, the current point, in R^N
  Vec point() const;
  /// Forward unit tangent of the current segment (= frame row 0 in the 3D modes; the
  /// Tangent2D row 0 is its normalised projection instead).
  /// \return the unit tangent in R^N
  Vec tangent() const;
  /// \return the options now
  const CurveWalkOptions& options() const { return opts_; }
  /// Change the options mid-walk (a viewer's or a script's choice): P, the orientation and
  /// the frame stay; the new choices act from the next vertex. Switching to Tangent2D fixes
  /// the current projection plane span(row 0, row 1); leaving it turns row 0 (the projected
  /// tangent) onto the tangent in that plane, so the 3D modes start from their invariant.
  /// \throw ArgumentError as the constructor (nothing changes then)
  /// \param opts  the new options
  void set_options(const CurveWalkOptions& opts);
  /// The rotation at every vertex crossed by the last walk() (record_transitions).
  /// \return one transition per vertex crossed, in order (empty unless record_transitions)
  const std::vector<CurveTransition>& last_transitions() const { return transitions_; }

  /// The mode's metric length of a segment (Euclidean, or projected for Tangent2D).
  /// \param s  a segment
  /// \return its length, >= 0
  double metric_length(Index s) const;

 private:
  Vec edge(Index s) const;            ///< V1 − V0 of segment s
  Vec projected(const Vec& v) const;  ///< onto the fixed plane (Tangent2D)
  void init_frame(const Vec& up, const Mat& plane);
  /// Rotate the frame at the vertex from forward tangent a to b; sigma = walk sign.
  /// Fills tr if non-null; returns the signed turning angle.
  double transition(const Vec& a, const Vec& b, double sigma, Index vertex, CurveTransition* tr);
  /// Apply the hinge rotation from → to (hinge_plane) as a stage.
  void hinge_stage(const Vec& from, const Vec& to, const Vec& fallback,
                   std::vector<RotationPlane>* stages);
  void apply_stage(const Vec& u, const Vec& v, double angle, std::vector<RotationPlane>* stages);
  /// Roll about row 0 so that `n` (unit, ⟂ row 0) becomes ±row 1 (sign nearest, or + when
  /// force_positive).
  void roll_normal_into_plane(const Vec& n, bool force_positive,
                              std::vector<RotationPlane>* stages);
  void point_into(Vec& out) const;

  const SimplicialComplex* c_;
  CurveWalkOptions opts_;
  int N_ = 0;
  Index seg_ = 0;
  double u_ = 0;    ///< parameter along seg_ from local vertex 0 to 1
  int orient_ = 1;  ///< +1: forward = local 0 → 1
  ViewFrame frame_;
  Mat plane_;         ///< N×2 orthonormal basis of the fixed projection plane (Tangent2D)
  Vec tangent_;       ///< forward unit tangent of seg_
  Vec prev_tangent_;  ///< forward tangent of the segment walked before the current one
  Vec normal_;        ///< current Frenet normal (kept across collinear vertices)
  int rotations_since_ = 0;
  /// N-vectors reused by every vertex transition (sized on the first), so a walk allocates
  /// nothing once warm; not part of the walker's state.
  struct Scratch {
    Vec a, b, e, r1, r2, c, t, n, k, fa, fb, hu, hv, empty;
  } w_;
  std::vector<CurveTransition> transitions_;  ///< of the last walk() (record_transitions)
};

/// Convenience: construct a walker, reset at `start`, walk `length`.
/// \param c       the curve
/// \param start   where to start
/// \param length  the arc length to walk, signed
/// \param opts    the walker's options
/// \return the walk
/// \throw ArgumentError as CurveWalker's constructor, reset() and walk()
CurveWalkResult walk_curve(const SimplicialComplex& c, const CurveStart& start, double length,
                           const CurveWalkOptions& opts = {});

/// Tolerance (relative to the longest of the two unit tangents, i.e. absolute on unit
/// vectors) below which two consecutive segments count as collinear: the Frenet normal is
/// then undefined and the previous one is kept (§2: "provided the curve's second derivative
/// does not vanish").
inline constexpr double kCollinear = 1e-12;

}  // namespace sw::walk
