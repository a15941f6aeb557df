#pragma once
/// \file walker.hpp
/// The interactive walker (paper §2–§5): what a viewer, a script, a haptic loop or a
/// benchmark drives with a controller, for curves (K = 1), surfaces (K = 2) and 3-manifolds
/// (K = 3, the 3-DOF controller of §5).
///
/// State: the interest point P (a SimplexPoint), the heading, and the view frame (rows x,
/// y, z (gaze), w…; origin P). Invariant after every step (facet mode): the current facet
/// lies in the frame's x–y plane (x–y–z for 3-manifolds; the tangent on x for curves) and P
/// is at the origin, so drawing the mesh through `frame()` shows the maximal projection.
/// `step(dx)` moves P by |dx| of arc length along the straightest geodesic of the heading, a
/// unit vector in the face layout that the walk carries across edges and vertices; dx turns it
/// by the angle dx turned on screen since the last step (from where the heading is shown,
/// after anything else moved the view), so a straight drag is the straightest geodesic in
/// every mode whatever the view frame does. In facet mode the frame accumulates hinge
/// rotations across edges (Eq. (1)) and turns about the gaze at vertices, so the heading also
/// stays where the drag points on screen. The state is a value: keep copies for undo
/// (state()/restore()).
///
/// Example:
/// \code
///   sw::walk::WalkMesh wm(mesh);
///   sw::walk::Walker w(wm, {0, {1/3., 1/3., 1/3.}}, sw::Vec2(1, 0));
///   w.step({0.05, 0});                 // walk right on screen
///   renderer.draw(mesh, w.frame());    // current face in the x–y plane at the centre
/// \endcode
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/point_array.hpp>
#include <spacewalk/walk/budget.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/vertex_frames.hpp>
#include <spacewalk/walk/vocabulary.hpp>
#include <spacewalk/walk/volume.hpp>

#include <optional>
#include <vector>

namespace sw::walk {

class Walkable;

/// How a Walker walks: its frame mode, policies, control and what it records.
struct WalkerOptions {
  /// Surfaces and curves: facet (§3), smooth (§4, surfaces) or vertex-frame (§4) control.
  FrameMode mode = FrameMode::kFacet;
  NdStrategy strategy = NdStrategy::kZWFirst;  ///< the N-D alternative of §3 (surfaces, N >= 4)
  BoundaryPolicy boundary =
      BoundaryPolicy::kStop;  ///< surfaces: stop or reflect at a boundary edge
  NonManifoldPolicy non_manifold =
      NonManifoldPolicy::kLeastBend;  ///< surfaces: least-bend or stop at a non-manifold edge
  Control control = Control::kWalk;   ///< push: P moves against the controller (§5)
  bool record_transitions = false;    ///< keep last_transitions() for animation
  bool record_path = false;           ///< keep last_path() (start, every crossing, end)
  /// Curves: how the tangent is brought back onto the screen line (§2).
  CurveMode curve_mode = CurveMode::kScreen2D;
  /// Curves: turn the discrete Frenet normal into the projection plane after each vertex
  /// (§2; CurveWalkOptions::frenet). Not with kTangent2D; kScreen2D implies it.
  bool frenet = false;
  /// Curves with the Frenet orientation: the N-D choice 1, 2 or 3 of §2 (how the turn inside
  /// the 3-simplex x0..x3 is performed; CurveWalkOptions::nd_choice).
  int nd_choice = 1;
  /// The crossing budget of one step (budget.hpp): a walker made by a Walkable refuses a
  /// step whose estimate is over it before walking; every walker stops a step there.
  long long max_crossings = kDefaultMaxCrossings;
};

/// The one interactive walker for every K: P, the heading and the view frame, moved by a
/// controller one step at a time (see the file comment).
class Walker {
 public:
  /// Undo-friendly state (a value).
  struct State {
    WalkState walk;                    ///< K = 2: point, heading (layout) and transported reference
    ViewFrame frame;                   ///< the view frame (origin = P)
    WalkStats stats;                   ///< counters since the last place()
    Index loop_face = 0;               ///< face where the holonomy reference was last reset
    Vec2 loop_reference;               ///< the reference vector at that moment (that face's layout)
    VolumeState volume;                ///< K = 3: point, direction and frame
    std::optional<CurveWalker> curve;  ///< K = 1: the curve walker (point, orientation, frame)
  };

  /// A surface walker.
  /// \param wm        mesh (must outlive the walker)
  /// \param start     start point
  /// \param heading   unit direction in start.face's layout
  /// \param tangents  required for smooth mode (must outlive the walker)
  /// \param frames    required for vertex-frame mode (the surface's; must outlive the walker)
  /// \throw ArgumentError on a bad start, or smooth / vertex-frame mode without its field
  /// \param opt       frame mode, policies, control, what to record, the crossing budget
  Walker(const WalkMesh& wm, const SurfacePoint& start, const Vec2& heading, WalkerOptions opt = {},
         const TangentField* tangents = nullptr, const VertexFrames* frames = nullptr);
  /// A curve walker (the 1D slider of §2: screen x moves along the tangent).
  /// \param curve  a K = 1 complex (must outlive the walker)
  /// \param start  segment and 2 barycentrics (of its local vertices 0, 1)
  /// \param frames  required for vertex-frame mode (the curve's; must outlive the walker)
  /// \throw ArgumentError if curve is not a curve, vertex-frame mode without frames, or as
  ///        place()
  /// \param opt       frame mode, policies, control, what to record, the crossing budget
  Walker(const SimplicialComplex& curve, const SimplexPoint& start, WalkerOptions opt = {},
         const VertexFrames* frames = nullptr);
  /// A 3-manifold walker (3-DOF controller, §5); heading screen up.
  /// \param volume  precomputed 3-manifold (must outlive the walker)
  /// \param start   tetrahedron and 4 barycentrics
  /// \throw ArgumentError as place()
  /// \param opt       frame mode, policies, control, what to record, the crossing budget
  Walker(const VolumeWalker& volume, const SimplexPoint& start, WalkerOptions opt = {});

  /// K of the complex walked: 1, 2 or 3.
  /// \return K
  int simplex_dimension() const { return k_; }
  /// \return the complex walked
  const SimplicialComplex& mesh() const { return *mesh_; }

  /// Move by the controller displacement dx (screen x, y; arc length |dx|; curves use x
  /// only). With Control::kPush P moves by −dx. Surfaces: the heading turns by the screen angle
  /// from the last step's dx (or from where the heading is shown) to this one, then P walks it.
  /// A step allocates nothing once the first steps have sized the walker's buffers (every K).
  /// \return the stop reason (length unless something stopped the walk; max-crossings when
  ///         the step met options().max_crossings)
  /// \throw ArgumentError for a non-finite dx; BudgetError (nothing moves) when the walker
  ///        was made by a Walkable and the step's estimated crossings are over the budget
  /// \param dx  the controller displacement on screen (x right, y up)
  StopReason step(const Vec2& dx);
  /// Refuse, before walking, a step of controller displacement dx (x, y, and z for a
  /// 3-manifold) whose crossings are estimated over options().max_crossings (walkers made by
  /// a Walkable; others pass): the estimate, then, where the walk may stop early, a walk of a
  /// copy without path or frames. step() checks every step; a script checks a line of steps
  /// as one walk. `what` names it in the message ("this step", "this walk").
  /// \throw BudgetError
  /// \param dx    the controller displacement
  /// \param what  the request, for the message
  void check_budget(const Vec3& dx, const char* what = "this step") const;
  /// The 3-DOF step (screen x, y and the gaze z): K = 3; other K use x, y.
  /// \param dx  the controller displacement (screen x, y and the gaze z)
  /// \return the stop reason, as step()
  /// \throw ArgumentError and BudgetError as step()
  StopReason step3(const Vec3& dx);
  /// Place P at a point (K + 1 barycentrics, renormalised); the frame is the maximal
  /// projection of that simplex, the heading screen up; holonomy and stats are reset.
  /// \throw ArgumentError for a simplex out of range, the wrong number of barycentrics,
  ///        barycentrics that are not positive, a degenerate simplex
  /// \param p  the simplex and its K + 1 barycentrics
  void place(const SimplexPoint& p);
  /// Set the heading from a screen direction (K = 2): turned in the face by the screen angle
  /// from where the heading is shown to screen_dir (projected onto the face when the face is
  /// seen edge-on); the next step's dx turns from screen_dir.
  /// \param screen_dir  the direction on screen (x right, y up), not zero
  void set_direction(const Vec2& screen_dir);
  /// Turn the frame about the gaze by `radians` (the heading on screen; not for curves,
  /// whose tangent stays on screen x).
  /// \param radians  the angle, counter-clockwise on screen
  void turn_heading(double radians);
  /// Replace the frame's rotation (a pasted view state; not for curves).
  /// \throw ArgumentError unless r is N×N
  /// \param r  the new rotation (N×N, orthonormal rows)
  void set_rotation(const Mat& r);

  /// \return the view frame now (origin = P; for a curve, the curve walker's)
  const ViewFrame& frame() const;
  /// Where P is, for any K.
  /// \return the simplex and its K + 1 barycentrics
  SimplexPoint where() const;
  /// The surface point (K = 2).
  /// \return P as a surface point
  /// \pre simplex_dimension() == 2
  const SurfacePoint& position() const { return s_.walk.at; }
  /// P in R^N.
  /// \return P's N coordinates
  Vec point() const;
  /// Heading as an ambient unit vector / on screen (x, y of the view frame).
  /// \return the heading in R^N (unit)
  Vec direction() const;
  /// \return the heading's (x, y) on screen in the current view frame
  Vec2 screen_direction() const;
  /// \return the counters since the last place()
  const WalkStats& stats() const { return s_.stats; }
  /// \return the options in force
  const WalkerOptions& options() const { return opt_; }
  /// Change the options; P and the frame stay (curves: CurveWalker::set_options). A walker
  /// made by a Walkable fetches the tangent field or vertex frames a mode needs from it.
  /// \throw ArgumentError for smooth mode without tangents, vertex-frame mode without frames
  ///        (surfaces and curves), smooth mode on a curve, a curve N-D choice outside 1..3,
  ///        or frenet with CurveMode::kTangent2D (nothing changes then)
  /// \param o  the new options
  void set_options(const WalkerOptions& o);
  /// Tangent planes for smooth mode (must outlive the walker).
  /// \param tangents  the surface's tangent field, or nullptr
  void set_tangents(const TangentField* tangents) { tangents_ = tangents; }
  /// Vertex frames for vertex-frame mode, of this surface or curve (must outlive the walker).
  /// \param frames  the vertex frames, or nullptr
  void set_vertex_frames(const VertexFrames* frames) { vframes_ = frames; }

  /// Holonomy readout (beyond the paper): the signed angle by which the parallel-transported
  /// reference vector has turned since reset_holonomy(), measured in that face's layout;
  /// NaN unless P is back in the face where it was reset (K = 2). For a closed loop it is the
  /// enclosed angle deficit (Gauss–Bonnet), mod 2π.
  /// \return the angle in radians, or NaN
  double holonomy_angle() const;
  /// Start measuring holonomy here: later readings compare the transported reference vector with
  /// the one it is now, in the current face (K = 2).
  void reset_holonomy();

  /// Frame transitions of the last step (record_transitions; K = 2: facet hinges, vertex
  /// turns, the §4 modes' updates; K = 3: one per facet crossing, edge or vertex hit), for
  /// animated playback: transitions()[k].frame_at(t).
  /// \return the transitions, in order (empty without record_transitions)
  const std::vector<FrameTransition>& last_transitions() const { return last_; }
  /// Vertex transitions of the last step (record_transitions, K = 1), each staged as its
  /// curve mode, Frenet orientation and N-D choice turn the frame (§2).
  /// \return the transitions, in order (empty without record_transitions)
  const std::vector<CurveTransition>& last_curve_transitions() const { return last_curve_; }
  /// The frame rotation part way (t ∈ [0,1]) through the last step's transitions (θ(t) = tθ
  /// per plane, staged as FrameTransition::frame_at says; several transitions share t
  /// equally; K = 2 and 3 facets, K = 1 curve vertices).
  /// \return false when there were none.
  /// \param t    the fraction of the step
  /// \param out  receives the N×N rotation
  bool transition_frame(double t, Mat& out) const;
  /// The whole view frame part way (t ∈ [0,1]) through the last step, as §2 and §3 draw it:
  /// translate P to the first pivot (P_edge), rotate about it by θ(t) = tθ, translate to
  /// the next pivot, …, translate to P'. The m rotations and m + 1 translations get equal
  /// shares of t. During a rotation the origin is its pivot, so the hinge edge (3-manifolds:
  /// the shared triangle; curves: the vertex) stays fixed on screen. Surfaces and 3-manifolds
  /// with record_transitions; curves in the facet modes (their vertex rotations).
  /// \return false when the last step had no transition.
  /// \param t    the fraction of the step
  /// \param out  receives the view frame (rotation and origin)
  bool transition_view(double t, ViewFrame& out) const;
  /// Points passed by the last step (record_path): start, every crossing / event, end.
  /// \return the points (empty without record_path)
  const PointArray& last_path() const { return path_; }

  /// Geodesics from P (K = 2; empty for other K) through trace_family: a fan around the
  /// heading on screen (up) or parallel lines offset sideways, with the walker's policies.
  /// A walker made by a Walkable holds the whole family to options().max_crossings.
  /// \param opt  kind, count, spread or spacing, trace length (opt.trace.length)
  /// \throw as trace_family; BudgetError as Walkable::family
  /// \return the members and totals
  FamilyResult family(FamilyOptions opt) const;

  /// \return a copy of the state (for undo)
  State state() const { return s_; }
  /// Back to a saved state; the current options stay in force.
  /// \param s  a state of this walker from state()
  void restore(const State& s);

 private:
  friend class Walkable;
  /// Whether a step of dx, walked without path or frames from a copy of the state, ends
  /// within the budget.
  bool step_fits(const Vec3& dx) const;
  /// The tangent field / vertex frames mode m needs, from the Walkable when there is one.
  void fetch_fields(FrameMode m);
  void sync_curve_frame();
  /// Vertex-frame mode on a curve: the interpolated frame, row x along the travel tangent.
  void curve_vertex_frame();
  /// K = 2: bring the start frame into the mode's plane (smooth, vertex frames).
  void start_in_mode();
  StopReason step_surface(const Vec2& dx);
  /// K = 2: turn the layout heading by the screen angle from the last step's controller
  /// direction (else from the heading's screen direction) to the unit `screen_dir`; the
  /// screen direction projected onto the face when the face is seen edge-on.
  void steer(const Vec2& screen_dir);

  int k_ = 2;
  const Walkable* walkable_ = nullptr;  ///< the Walkable that made this walker, if one did
  const SimplicialComplex* mesh_ = nullptr;
  const WalkMesh* wm_ = nullptr;
  const VolumeWalker* volume_ = nullptr;
  const TangentField* tangents_ = nullptr;
  const VertexFrames* vframes_ = nullptr;
  WalkerOptions opt_;
  State s_;
  std::vector<FrameTransition> last_;
  std::vector<CurveTransition> last_curve_;  ///< K = 1: the vertex rotations of the last step
  Vec last_start_;                           ///< P before the last step
  PointArray path_;
  // Kept between steps so a step allocates nothing (step latency); not part of the
  // state: restart() reloads the frame from s_ at every step.
  std::optional<FrameTracker> tracker_;
  // K = 2: the controller direction of the last step, which the heading was walked along;
  // forgotten (the heading's screen direction is used) when anything but a step moved the
  // frame, the heading or P. Not part of the state.
  Vec2 drag_ = Vec2(0, 1);
  bool drag_valid_ = false;
  Vec scratch_;                   // ambient controller direction
  CurveWalkResult curve_step_;    // K = 1: the last step, its storage reused
  VolumeWalkResult volume_step_;  // K = 3: the same
  VolumeScratch volume_work_;
};

}  // namespace sw::walk
