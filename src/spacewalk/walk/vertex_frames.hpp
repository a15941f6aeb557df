#pragma once
/// \file vertex_frames.hpp
/// Vertex-frame control (paper §4): "we must choose an entire *coordinate frame*, not just a
/// normal, at each vertex; if we can choose frames that fit with their neighbors in an
/// appealing way, we can proceed using standard quaternion spherical interpolations [18]".
///
/// The frames. Every vertex v gets an orthonormal N×N frame F_v (rows x, y, z, w, …, det +1)
/// whose rows x, y span the vertex tangent plane (surfaces: TangentField's plane, i.e. ⟂ the
/// angle-weighted normal in R^3, the dominant 2-plane of the incident faces in R^N; curves:
/// row x is the tangent line, the bisector of the two segment directions, and row y the
/// discrete Frenet normal, the curvature vector T_out − T_in made ⟂ to it).
/// The free rotation (in the tangent plane, and of the normal space above R^3) is fitted to
/// the neighbours by parallel transport along a breadth-first spanning tree of the edge graph:
/// a child's frame is its parent's frame moved by the minimal rotation taking the parent's
/// tangent plane onto the child's (R^3: the rotation about n_p × n_c). Curves keep the Frenet
/// normal's sign continuous along the tree and transport it across straight runs.
///
/// Holonomy. Transport round a loop of the edge graph turns the frame by the loop's enclosed
/// curvature, so no choice fits every neighbour (a sphere has no nonvanishing tangent field):
/// along the tree the frames agree exactly, across the other edges they differ by the
/// holonomy of the loop the edge closes, O(h) away from the few vertices where the tree's
/// branches meet, O(1) near those. A one-sided surface (Möbius band, RP², Klein bottle) adds
/// an orientation flip across one ring of edges.
///
/// Interpolation across a face: the three vertex frames are first made to agree with the
/// face's orientation (a frame whose x–y plane is reversed relative to the face is turned by π
/// in its y–last-row plane), then blended by successive slerps,
/// I(b) = S(S(F_0, F_1, b_1/(b_0+b_1)), F_2, b_2): on each edge this is S of that edge's two
/// frames, so I is continuous across edges and equals F_v at a vertex. S (slerp_tilt_twist)
/// splits the relative rotation of two frames into the tilt (the minimal rotation between
/// their tangent planes) and the twist (the rest, which keeps the plane: the holonomy part)
/// and slerps each: R^3 with unit quaternions (Shoemake [18]), N ≥ 4 with the SO(N) geodesic
/// (FrameGeodesic). Without the split, a plain slerp of two frames that twist by O(1) (near
/// the tree's meeting points) tilts the gaze off the great circle between the vertex normals
/// by O(h), and the gaze error of the whole mesh drops from second order (measured: error ÷ 4
/// per halving of the edges on a sphere and a torus) to order 1.5. S is symmetric
/// (S(a, b, t) = S(b, a, 1 − t)) and is the plain slerp when the frames do not twist.
/// Curves slerp the two end frames of a segment (slerp_frames; their Frenet frames do not
/// twist on a tree).
///
/// The view frame. Where the frames disagree (holonomy, orientation), I itself jumps across
/// an edge or turns quickly in the plane. The walker therefore shows V = C·I, where C turns
/// rows x, y in their own plane (and, where the overlap is orientation-reversing, also by π in
/// the y–last-row plane) by the amount that moves the picture least from the previous view
/// (align_view): the gaze and the hidden axes are exactly the interpolated vertex frame's, the
/// heading on screen is continuous, and the frame change per step is O(step).
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>

#include <vector>

namespace sw::walk {

/// Per-vertex frames and their interpolation (§4), for a surface (K = 2) or a curve (K = 1).
class VertexFrames {
 public:
  /// Frames of a surface's vertices.
  /// \param wm        the surface (must outlive this object)
  /// \param tangents  its vertex tangent planes (used during construction only)
  /// \throw ArgumentError if the tangent field belongs to a mesh of another dimension
  VertexFrames(const WalkMesh& wm, const TangentField& tangents);
  /// Frames of a curve's vertices (tangent line and Frenet-fitted normal, §2 and §4).
  /// \param curve  a K = 1 complex with N >= 2 (must outlive this object)
  /// \throw ArgumentError if it is not a curve
  explicit VertexFrames(const SimplicialComplex& curve);

  /// \return N, the size of each frame
  int dimension() const { return n_; }
  /// K of the complex the frames belong to (1 or 2).
  /// \return 1 or 2
  int simplex_dimension() const { return k_; }
  /// Number of breadth-first trees (one per connected component with a simplex).
  /// \return the number of trees
  Index num_roots() const { return roots_; }

  /// The frame of vertex v (rows x, y, z, …). \pre 0 <= v < number of vertices
  /// \param v  a vertex
  /// \return its N×N frame
  Mat vertex_frame(Index v) const;

  /// The interpolated frame at a surface point (K = 2): face-oriented vertex frames blended
  /// by successive slerps (see the file comment). Rows orthonormal, det +1.
  /// \param p    point in a face of the mesh (barycentrics summing to 1)
  /// \param out  resized to N×N
  /// \pre simplex_dimension() == 2
  void frame_at(const SurfacePoint& p, Mat& out) const;

  /// The interpolated frame at parameter u ∈ [0,1] of segment s (K = 1): the slerp of the two
  /// end frames, each first turned (by π in its x–y plane) so that row x points from local
  /// vertex 0 to local vertex 1. Row x is the interpolated tangent line.
  /// \pre simplex_dimension() == 1
  /// \param s    a segment of the curve
  /// \param u    the parameter along it, 0 at local vertex 0, 1 at local vertex 1
  /// \param out  resized to N×N
  void curve_frame_at(Index s, double u, Mat& out) const;

 private:
  void build_surface(const WalkMesh& wm, const TangentField& tangents);
  void build_curve(const SimplicialComplex& c);
  Eigen::Map<const Mat> frame_map(Index v) const;

  const SimplicialComplex* mesh_ = nullptr;
  const WalkMesh* wm_ = nullptr;
  int n_ = 0, k_ = 0;
  Index roots_ = 0;
  std::vector<double> frames_;  // N×N per vertex, column-major
};

/// The geodesic interpolation of two frames (rows, det +1) at t ∈ [0,1]: Shoemake's
/// quaternion slerp along the shorter arc for N = 3, the SO(N) geodesic (FrameGeodesic)
/// otherwise. slerp(a, b, 0) = a and slerp(a, b, 1) = b to round-off.
/// \throw ArgumentError if the frames have opposite orientation
/// \param a  the frame at t = 0
/// \param b  the frame at t = 1
/// \param t  the fraction
/// \return the interpolated frame (rows orthonormal, det +1)
Mat slerp_frames(const Mat& a, const Mat& b, double t);

/// The tilt–twist slerp of two frames whose x–y planes are near and alike oriented: the
/// minimal rotation from a's tangent plane towards b's at fraction t, composed with fraction
/// t of the remaining rotation about the plane (see the file comment). Rows orthonormal,
/// det +1; t = 0 gives a, t = 1 gives b.
/// \pre a, b orthonormal rows, det +1, the angle between their planes below π/2
/// \param a  the frame at t = 0
/// \param b  the frame at t = 1
/// \param t  the fraction
/// \return the interpolated frame
Mat slerp_tilt_twist(const Mat& a, const Mat& b, double t);

/// Turn frame `f` into the view frame that keeps continuity with `previous`: rows x, y turned
/// in their own plane by the angle that best aligns them with previous's rows x, y (2×2
/// orthogonal Procrustes), after turning by π in the y–last-row plane when the overlap is
/// orientation-reversing. The other rows are f's (the last one possibly negated).
/// \param previous  N×N, orthonormal rows
/// \param f         N×N, orthonormal rows, updated in place
void align_view(const Mat& previous, Mat& f);

}  // namespace sw::walk
