#pragma once
/// \file rotation.hpp
/// Frame machinery shared by every walker (curves, surfaces, 3-manifolds): the plane rotation
/// of Hanson & Ma Eq. (1), the hinge rotation between facets (§3, Figure 6), the minimal
/// rotation between two k-planes (facets, or the tangent planes of §4), and geodesic
/// interpolation between two orthonormal frames (the "geodesic rotation" of alternative (3)
/// of §3, Figure 7; Shoemake-style slerp generalised to SO(N)).
///
/// Conventions.
///  - A view frame R (sw::ViewFrame::rotation) is N×N with orthonormal ROWS x, y, z, w, ….
///    A vertex V is displayed at R (V - P).
///  - Rotating the displayed object by G (a rotation written in view coordinates) is
///    R ← G R (apply_left); rotating the object by H written in ambient coordinates before
///    viewing is R ← R H (apply_right). Both cost O(N²) per plane: only the frame is touched,
///    never the vertex array (§3 asks to rotate "every vertex"; we rotate the frame instead).
///  - A RotationPlane {u, v, angle} turns u towards v by `angle` in span(u, v), leaving the
///    orthogonal complement fixed. Eq. (1) with (Â, Ĉ, θ) turns Ĉ towards Â by θ, i.e. it is
///    RotationPlane{Ĉ, Â, θ}, and takes B̂ = Â cos θ + Ĉ sin θ onto Â.
///  - Animation: the rotation at parameter t ∈ [0,1] uses angle t·θ in every plane (§3,
///    "θ(t) = tθ").
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/tolerances.hpp>

#include <vector>

namespace sw::walk {

/// Largest N for which the frame updates (rotate_plane_left, rotate_plane_to_xy, the
/// smooth-mode FrameTracker) keep their N-sized temporaries on the stack; larger N uses heap
/// temporaries (same arithmetic).
inline constexpr int kStackDimension = 16;

/// Apply Eq. (1) to the accumulated frame: the displayed object is rotated in the plane of
/// the orthonormal view-space vectors (â, ĉ) by θ, turning ĉ towards â (B̂ = â cos θ + ĉ sin θ
/// goes onto â). Implemented as R ← G R with G from Eq. (1), two rank-one updates: O(N²).
/// \param frame  N×N frame (rows x, y, z, …), updated in place
/// \param a_hat  unit vector in view coordinates (length N)
/// \param c_hat  unit vector in view coordinates, orthogonal to a_hat
/// \param theta  rotation angle (radians); pass t·θ to animate
/// \pre a_hat ⟂ c_hat, both unit, sizes equal frame.rows()
void plane_rotation(Mat& frame, const Vec& a_hat, const Vec& c_hat, double theta);

/// frame ← G frame for the plane rotation turning u towards v by `angle` (orthonormal
/// N-vectors, N = frame.rows()): the two rank-one updates of plane_rotation(), with their
/// temporaries on the stack for N ≤ kStackDimension, so nothing is allocated (the frame update
/// runs it at every crossing / path point). Rotation::apply_left uses it.
/// \param frame  N×N frame (rows x, y, z, …), updated in place
/// \param u      unit vector in view coordinates
/// \param v      unit vector in view coordinates, orthogonal to u
/// \param angle  the angle (radians)
/// \pre u ⟂ v, both unit, sizes equal frame.rows()
void rotate_plane_left(Mat& frame, const Eigen::Ref<const Vec>& u, const Eigen::Ref<const Vec>& v,
                       double angle);

/// Rows r ← G r of `frame` for the ambient plane rotation G turning u towards v by `angle`
/// (the object rotated in ambient coordinates, frame ← frame Gᵀ): two rank-one updates with
/// their temporaries on the stack for N ≤ kStackDimension, as rotate_plane_left.
/// \pre u ⟂ v, both unit, sizes equal frame.cols()
/// \param frame  N×N frame (rows x, y, z, …), updated in place
/// \param u      unit vector in ambient coordinates
/// \param v      unit vector in ambient coordinates, orthogonal to u
/// \param angle  the angle (radians)
void rotate_plane_ambient(Mat& frame, const Eigen::Ref<const Vec>& u,
                          const Eigen::Ref<const Vec>& v, double angle);

/// One plane of a rotation: turns `u` towards `v` (orthonormal) by `angle`.
struct RotationPlane {
  /// \var u
  /// the vector that turns (unit)
  Vec u, v;            ///< the vector u turns towards (unit, ⟂ u)
  double angle = 0.0;  ///< radians, from u towards v
};

/// A rotation of R^N written as a sequence of plane rotations, applied in order
/// (planes[0] first). For minimal_rotation() and rotation_between() the planes are mutually
/// orthogonal so the order does not matter; strategies (1)/(2) of §3 chain two planes that
/// are not orthogonal, and then the order is the path of the animation.
struct Rotation {
  std::vector<RotationPlane> planes;  ///< applied in order, planes[0] first

  /// \return whether there is no plane
  bool is_identity() const { return planes.empty(); }
  /// Sum of |angle| over the planes (a path length in SO(N) when planes are orthogonal).
  /// \return the sum, in radians
  double total_angle() const;
  /// v rotated by the rotation at parameter t (angles t·θ).
  /// \param v  a vector in the planes' coordinates
  /// \param t  the parameter, 1 for the whole rotation
  /// \return the rotated vector
  Vec apply(const Vec& v, double t = 1.0) const;
  /// The N×N matrix of the rotation at parameter t.
  /// \param n  N
  /// \param t  the parameter, 1 for the whole rotation
  /// \return the N×N matrix G(t)
  Mat matrix(int n, double t = 1.0) const;
  /// frame ← G(t) frame: the planes are in view coordinates of `frame` (object rotated on
  /// screen). O(N²) per plane.
  /// \param frame  N×N frame, updated in place
  /// \param t      the parameter, 1 for the whole rotation
  void apply_left(Mat& frame, double t = 1.0) const;
  /// frame ← frame G(t): the planes are in ambient coordinates. O(N²) per plane.
  /// \param frame  N×N frame, updated in place
  /// \param t      the parameter, 1 for the whole rotation
  void apply_right(Mat& frame, double t = 1.0) const;
  /// The inverse rotation (planes reversed, angles negated).
  /// \return the rotation that undoes this one
  Rotation inverse() const;
};

/// One change of a walker's view frame (rotation part), animatable: the facet transitions of
/// surfaces (frames.hpp) and 3-manifolds (volume.hpp), turns at vertices, the smooth and
/// vertex-frame modes' updates.
struct FrameTransition {
  /// \var before
  /// the frame before (rows x, y, z, …)
  Mat before, after;  ///< the frame after (rows x, y, z, …)
  Rotation path;      ///< planes in view coordinates (apply_left), applied in order
  /// The planes run one after another, each over an equal share of t (§3's alternatives 1
  /// and 2: "first … then"; a 3-manifold's hinge, then its hidden-axis alignments); false:
  /// all at once, θ(t) = tθ in every plane (mutually orthogonal planes: the SO(N) geodesic).
  bool staged = false;
  /// The point the rotation turns about, in R^N (§2, §3: "translate P_edge to the origin,
  /// rotate"): the crossing point on the hinge edge or facet, the vertex for a turn at a
  /// vertex, the path point for the smooth and vertex-frame modes. Displayed through the view
  /// frame {frame_at(t), pivot}, the hinge stays where it was on screen while the rotation runs.
  Vec pivot;
  /// The frame at t ∈ [0,1]: t = 0 gives `before`, t = 1 `after` exactly; in between the
  /// planes with angle θ(t) = tθ, all at once or, when staged, plane k over
  /// t ∈ [k/m, (k+1)/m] after the planes before it have turned fully.
  /// \param t  the parameter in [0, 1]
  /// \return the N×N frame, rows orthonormal
  Mat frame_at(double t) const;
};

/// The hinge rotation of §3 (Figure 6), Gram–Schmidt form: the rotation in span(from, to)
/// taking unit `from` onto unit `to`, with Ĉ = (from − to cos θ)/sin θ, cos θ = from·to.
/// With from = B̂ (new facet, perpendicular to the edge) and to = Â (old facet) this is exactly
/// Eq. (1). The identity when |sin θ| ≤ tol::kParallel (the paper's "no rotation takes place").
/// Anti-parallel vectors (a facet folded flat onto its neighbour, θ = π) need a plane: the
/// rotation is by π in span(from, fallback) where fallback is made orthogonal to `from`.
/// \param from      unit vector
/// \param to        unit vector, same size
/// \param fallback  used only when from ≈ −to: a direction orthogonal to the hinge (e.g. the
///                  old facet's normal); if empty or parallel to `from`, a coordinate axis
/// \return a Rotation with at most one plane
/// \throw ArgumentError if sizes differ or a vector is not finite / zero
Rotation hinge_rotation(const Vec& from, const Vec& to, const Vec& fallback = Vec());

/// The plane of hinge_rotation(from, to, fallback), written into caller-kept vectors so a
/// walker's step allocates nothing once they are sized: u turns towards v by `angle`.
/// \param u, v  outputs (resized to N; must not alias the inputs)
/// \return false when the hinge rotation is the identity (nothing written to v, angle)
/// \pre from and to unit, of one size; fallback empty or of that size
/// \param from      unit vector (as hinge_rotation())
/// \param to        unit vector, same size
/// \param fallback  as hinge_rotation()
/// \param angle     output: the angle u turns towards v by
bool hinge_plane(const Eigen::Ref<const Vec>& from, const Eigen::Ref<const Vec>& to,
                 const Eigen::Ref<const Vec>& fallback, Vec& u, Vec& v, double& angle);

/// The minimal rotation taking the k-plane span(from) onto the k-plane span(to) (columns,
/// orthonormal, N×k each): the principal angles θ_i and principal vectors u_i, v_i come from
/// the SVD UᵀV = Y Σ Zᵀ (cos θ_i = σ_i); the rotation turns u_i into v_i in each of the
/// mutually orthogonal planes span(u_i, v_i) and fixes everything orthogonal to both planes.
/// Used for facets and for the interpolated tangent planes of §4 (Eq. (1) with tangent
/// planes in place of facets). The principal angles are in [0, π/2] (unoriented planes).
/// \param from  N×k, orthonormal columns
/// \param to    N×k, orthonormal columns
/// \return the rotation (planes in the coordinates of the inputs); also `principal_angles`
///         if non-null receives θ_1..θ_k (ascending)
/// \throw ArgumentError on size mismatch
/// \param principal_angles  if non-null, receives θ_1..θ_k, ascending
Rotation minimal_rotation(const Mat& from, const Mat& to, Vec* principal_angles = nullptr);

/// Apply to `frame` the minimal rotation (as minimal_rotation(plane, I_{N×2})) that takes the
/// 2-plane span(plane) onto the view's x–y plane: R ← G R. This is Eq. (1) with tangent planes
/// (§4), the smooth-mode frame update, written without heap allocation for N ≤
/// kStackDimension: the principal vectors come from the 2×2 SVD of plane's first two rows.
/// \param frame   N×N, rows orthonormal; updated in place
/// \param plane   N×2, orthonormal columns, in view coordinates of `frame`
/// \param record  if non-null, receives the rotation's planes (for animation)
/// \return false (frame untouched) when the planes already agree (every sin θ_i ≤ kParallel)
/// \throw ArgumentError on size mismatch
bool rotate_plane_to_xy(Mat& frame, const Eigen::Ref<const Mat>& plane, Rotation* record = nullptr);

/// The rotation G with G `from` = `to` along the geodesic of SO(N): Q = to fromᵀ
/// (row frames: to = Q from) decomposed by the real Schur form into mutually orthogonal
/// plane rotations (the relative rotation's logarithm, block by block).
/// \param from  N×N orthonormal rows
/// \param to    N×N orthonormal rows
/// \throw ArgumentError if the frames have opposite orientation (det Q = −1: no geodesic
///        inside SO(N)) or sizes differ
/// \return the planes, mutually orthogonal, in view coordinates of `from` (apply_left)
Rotation rotation_between(const Mat& from, const Mat& to);

/// Geodesic interpolation between two orthonormal frames (rows): frame_at(0) = from,
/// frame_at(1) = to exactly, and in between the constant-speed geodesic of SO(N)
/// (angle t·θ_i in every invariant plane of the relative rotation). Alternative (3) of §3.
class FrameGeodesic {
 public:
  /// The geodesic between two empty frames (frame_at() gives an empty matrix).
  FrameGeodesic() = default;
  /// \throw ArgumentError as rotation_between()
  /// \param from  N×N orthonormal rows: the frame at t = 0
  /// \param to    N×N orthonormal rows: the frame at t = 1
  FrameGeodesic(Mat from, Mat to);
  /// The frame at t ∈ [0,1] (clamped), rows orthonormal.
  /// \param t  the parameter
  /// \return the N×N frame
  Mat frame_at(double t) const;
  /// The relative rotation (view coordinates of `from`; apply_left).
  /// \return the planes of rotation_between(from, to)
  const Rotation& rotation() const { return rot_; }
  /// Geodesic length sqrt(Σ θ_i²) in SO(N) (Frobenius metric / √2).
  /// \return the length in radians
  double angle() const;
  /// \return the frame at t = 0
  const Mat& from() const { return from_; }
  /// \return the frame at t = 1
  const Mat& to() const { return to_; }

 private:
  Mat from_, to_;
  Rotation rot_;
};

/// Re-orthonormalisation policy of the accumulated frame. Each plane rotation costs a few
/// ulps of orthonormality; left alone the drift grows like √n (random round-off) to n ulps.
/// The walker re-orthonormalises (modified Gram–Schmidt over the rows, twice; row x first so
/// the screen direction is kept exactly) every kReorthonormalizeEvery rotations, which keeps
/// max |RRᵀ − I| around 1e-15, far below the 1e-12 guarantee, at amortised O(N³/16).
inline constexpr int kReorthonormalizeEvery = 16;

/// Count one rotation applied to `frame`; re-orthonormalise when the count reaches
/// kReorthonormalizeEvery (then reset it). \return true if it re-orthonormalised.
/// \param frame            N×N, rows re-orthonormalised in place when due
/// \param rotations_since  the count, kept by the caller
bool keep_orthonormal(Mat& frame, int& rotations_since);

/// Complete a partial orthonormal set of rows deterministically: the unit coordinate axis
/// whose residual after removing rows [0, k) of `rows` is largest, that residual normalised
/// (orthogonal to those rows; the next row of a frame).
/// \param rows  at least k orthonormal rows of length N
/// \param k     number of rows already set, 0 <= k < N
/// \return a unit N-vector orthogonal to rows 0..k−1
Vec axis_completion(const Mat& rows, int k);

}  // namespace sw::walk
