#pragma once
/// \file walker.hpp
/// The interactive surface walker (paper §3–§5): what a viewer drives with the mouse.
///
/// State: the interest point P (SurfacePoint), the unit heading in P's face, and the view
/// frame (rows x, y, z(gaze), w…; origin P). Invariant after every step (facet mode): the
/// current face lies in the frame's x–y plane and P is at the origin, so drawing the mesh
/// through `frame()` shows the maximal projection. `step(dx)` moves P by |dx| of arc length
/// along the straightest geodesic in the screen direction dx; across edges the frame
/// accumulates hinge rotations (Eq. (1)), so a straight drag stays straight on screen.
/// The state is a small copyable value: keep copies for undo (state()/restore()).
///
/// Example:
/// \code
///   sw::walk::WalkMesh wm(mesh);
///   sw::walk::Walker w(wm, {0, {1/3., 1/3., 1/3.}}, sw::Vec2(1, 0));
///   w.step({0.05, 0});                 // walk right on screen
///   renderer.draw(mesh, w.frame());    // current face in the x–y plane at the centre
/// \endcode
#include <spacewalk/core/frame.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace sw::walk {

struct WalkerOptions {
  FrameMode mode = FrameMode::facet;
  NdStrategy strategy = NdStrategy::z_w_first;
  BoundaryPolicy boundary = BoundaryPolicy::stop;
  NonManifoldPolicy non_manifold = NonManifoldPolicy::least_bend;
  Control control = Control::walk;  ///< push: P moves against the controller (§5)
  bool record_transitions = false;  ///< keep last_transitions() for animation
};

class Walker {
 public:
  /// Undo-friendly state (a value).
  struct State {
    WalkState walk;
    ViewFrame frame;
    WalkStats stats;
    Index loop_face = 0;  ///< face where the holonomy reference was last reset
    Vec2 loop_reference;  ///< the reference vector at that moment (that face's layout)
  };

  /// \param wm        mesh (must outlive the walker)
  /// \param start     start point
  /// \param heading   unit direction in start.face's layout
  /// \param tangents  required for smooth mode (must outlive the walker)
  /// \throw ArgumentError on a bad start, or smooth mode without tangents
  Walker(const WalkMesh& wm, const SurfacePoint& start, const Vec2& heading, WalkerOptions opt = {},
         const TangentField* tangents = nullptr);

  /// Move by the controller displacement dx (screen x, y; arc length |dx|). With Control::push
  /// P moves by −dx. The heading becomes the walked direction.
  /// \return the stop reason (length unless a boundary / non-manifold edge was hit)
  StopReason step(const Vec2& dx);
  /// Set the heading from a screen direction (projected onto the current face).
  void set_direction(const Vec2& screen_dir);

  const ViewFrame& frame() const { return s_.frame; }
  const SurfacePoint& position() const { return s_.walk.at; }
  Vec point() const { return wm_->point(s_.walk.at); }
  /// Heading as an ambient unit vector / on screen (x, y of the view frame).
  Vec direction() const { return wm_->lift(s_.walk.at.face, s_.walk.direction); }
  Vec2 screen_direction() const;
  const WalkStats& stats() const { return s_.stats; }
  const WalkerOptions& options() const { return opt_; }
  void set_options(const WalkerOptions& o);

  /// Holonomy readout (beyond the paper): the signed angle by which the parallel-transported
  /// reference vector has turned since reset_holonomy(), measured in that face's layout;
  /// NaN unless P is back in the face where it was reset. For a closed loop it is the
  /// enclosed angle deficit (Gauss–Bonnet), mod 2π.
  double holonomy_angle() const;
  void reset_holonomy();

  /// Frame transitions of the last step (record_transitions), for animated playback:
  /// transitions()[k].frame_at(t).
  const std::vector<FrameTransition>& last_transitions() const { return last_; }

  State state() const { return s_; }
  void restore(const State& s) { s_ = s; }

 private:
  const WalkMesh* wm_;
  const TangentField* tangents_;
  WalkerOptions opt_;
  State s_;
  std::vector<FrameTransition> last_;
  // Kept between steps so a step allocates nothing (step latency); not part of the
  // state: restart() reloads the frame from s_ at every step.
  std::optional<FrameTracker> tracker_;
  Vec scratch_;  // ambient controller direction
};

}  // namespace sw::walk
