#pragma once
/// \file session.hpp
/// The viewer's state without any window: the mesh, the walker, the toggles, the history,
/// the trail, the families, the 4D rolling ball and the animated transitions. The GLFW
/// viewer (viewer.hpp) turns keys, mouse and gamepad into these calls; `spacewalk walk
/// --script` runs the same calls headless (script.hpp), so both behave identically. The
/// state machine is session.cpp, the view-state JSON view_state.cpp, the script runner
/// script_runner.cpp (one table row per command; the words of settings in walk/words.hpp and
/// render/words.hpp). What is walked, and how, is the library's walk::Walkable.
#include <spacewalk/app/script.hpp>
#include <spacewalk/core/frame.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/render/cutaway.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/walk/walkable.hpp>
#include <spacewalk/walk/walker.hpp>

#include <nlohmann/json_fwd.hpp>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sw::app {

/// What the walking view shows of a 3-manifold.
enum class VolumeView { kWhole, kCut, kSlice };

/// Everything a user can toggle (also the "settings" part of the view-state JSON).
struct Settings {
  bool push = false;  ///< push the manifold instead of walking forward on it (§5)
  /// Control (§3, §4): facet, smooth (surfaces) or vertex frames (surfaces and curves).
  walk::FrameMode frame_mode = walk::FrameMode::kFacet;
  int strategy = 1;  ///< N-D transition alternative of §3 (1, 2, 3)
  /// Curves: how the tangent comes back onto the screen line at a vertex (§2).
  walk::CurveMode curve_mode = walk::CurveMode::kScreen2D;
  bool frenet = false;  ///< curves: Frenet orientation (§2; screen-2d implies it)
  int nd_choice = 1;    ///< curves with Frenet: N-D choice of §2 (1, 2, 3)
  render::Orientation orientation =
      render::Orientation::kScreen;                  ///< walking view: screen or treadmill (§5)
  render::Shading shading = render::Shading::kFlat;  ///< flat or smooth shading
  render::Projection4D projection =
      render::Projection4D::kPerspective;  ///< 4D → 3D: perspective or orthographic
  /// \var depth
  /// colour by 4D depth; set by open() to render::default_depth_color(N)
  /// \var surface
  /// draw the simplices
  /// \var trail
  /// draw the walker's trail
  /// \var wireframe
  /// draw the mesh's edges
  bool surface = true, trail = true, depth = false, wireframe = false,
       tubes = false;  ///< families as tubes
  /// \var inset
  /// the global view of the whole object in a corner
  /// \var ui
  /// the panel
  bool inset = true, ui = true, marker = true;  ///< the interest-point marker
  bool xray = true;       ///< face, trail and paths shown dimmed through the sheets that hide them
  double eye4 = 4.0;      ///< 4D eye distance, object radii
  double distance = 1.2;  ///< walking-view camera distance, object radii
  double anim_seconds = 0.25;  ///< duration of one transition (0 = instant)
  double speed = 0.25;         ///< keyboard walking speed, object radii per second
  double opacity = 1.0;        ///< surface opacity, 0..1
  /// 3-manifolds: the whole volume, a cut-away around the walker or the slice through it
  /// (render/cutaway.hpp), the walking view then showing that surface, opaque.
  VolumeView volume_view = VolumeView::kWhole;
  render::CutShape cut_shape = render::CutShape::kBall;  ///< what the cut-away keeps
  double cut_radius = 0.35;  ///< cut-away ball radius or slab half thickness, object radii
  /// The crossing budget of one step, one `walk` line or one family (walk/budget.hpp).
  long long max_crossings = walk::kDefaultMaxCrossings;
};

/// The positioning choices of §2 (curves) and §3 (surfaces) a user can make, each shown
/// in the panel and accepted by a script only where it applies (Session::inapplicable).
enum class Choice {
  kFrameMode,  ///< `mode`: facet (§3) or smooth (§4) frames; surfaces
  kStrategy,   ///< `strategy`: the N-D alternatives of §3; facet mode, surfaces in R^N, N >= 4
  kCurveMode,  ///< `curve-mode`: 2D tangent / 3D tangent 2D or 3D adjustment (§2); N >= 3
  kFrenet,     ///< `frenet`: Frenet orientation (§2); curves in R^N, N >= 3, a 3D tangent mode
  kNdChoice,   ///< `nd-choice`: the N-D choices 1–3 of §2; curves with the Frenet orientation
};

/// The viewer's state and every action on it, without a window (see the file comment).
class Session {
 public:
  /// Open a mesh file or shape spec and place the walker at face 0's centre.
  /// \param open  how files are read and built (welding); kept for later open() calls
  /// \throw as sw::open_mesh
  /// \param spec  a mesh file or shape spec
  explicit Session(const std::string& spec, const OpenOptions& open = {});
  /// Ends the session (a haptic loop keeps its own Walkable).
  ~Session();

  /// Replace the mesh (drop on the window, open from the panel). \throw as open_mesh
  /// \param spec  a mesh file or shape spec
  void open(const std::string& spec);
  /// \return the complex shown
  const SimplicialComplex& mesh() const { return walkable_->mesh(); }
  /// \return the file or spec it was opened from
  const std::string& spec() const { return spec_; }
  /// What is walked: the mesh and its walking data (shared: the haptic loop keeps the one it
  /// started on while the session opens another).
  /// \return the Walkable of the mesh
  const walk::Walkable& walkable() const { return *walkable_; }
  /// The Walkable, shared (a haptic loop holds it while the session may open another mesh).
  /// \return the shared Walkable
  std::shared_ptr<const walk::Walkable> shared_walkable() const { return walkable_; }
  /// Whether the mesh is walked (false: shown only, e.g. every simplex degenerate).
  /// \return whether there is a walker
  bool has_walker() const { return walker_.has_value(); }
  /// The library walker the session drives (null when the mesh is shown, not walked).
  /// \return the walker, or nullptr
  const walk::Walker* walker() const { return walker_ ? &*walker_ : nullptr; }

  /// The toggles; call apply_settings() after changing the walking ones.
  Settings settings;
  /// Apply changed settings to the walker (mode, strategy, the curve choices of §2); P stays.
  void apply_settings();
  /// Whether a positioning choice applies to this mesh (K, N) and the current settings.
  /// \return empty when it does; else why not, as one clause ("applies to facet mode on
  ///         surfaces in R^N, N >= 4; this surface lies in R^3")
  /// \param c  the choice
  std::string inapplicable(Choice c) const;

  // ---- control (each records history for undo)
  /// Walk by dx in screen units (size 2, or 3 for 3-manifolds); push mode negates it.
  /// \throw BudgetError (nothing moves) for a step over settings.max_crossings
  /// \param dx  the controller displacement
  void step(const Vec& dx);
  /// Refuse, before the first of them, steps adding up to dx (a script's `walk` line) whose
  /// crossings are estimated over settings.max_crossings. \throw BudgetError
  /// \param dx  the sum of the steps
  void check_walk(const Vec& dx) const;
  /// Place the walker at a point of simplex `face` (recorded for undo; the view animates there).
  /// \param face  the simplex
  /// \param bary  its K + 1 barycentrics (renormalised)
  /// \throw ArgumentError as walk::Walker::place (nothing changes then)
  void place(Index face, const Vec& bary);
  /// Place the walker at the point of the surface nearest to ambient x (K = 2).
  /// \param x  a point of R^N
  /// \throw ArgumentError as walk::locate
  void place_near(const Vec& x);
  /// Turn the heading about the gaze (recorded for undo; animated).
  /// \param degrees  the angle, counter-clockwise on screen
  void heading(double degrees);
  /// Turn the heading so that screen up points along the ambient direction `dir` (its
  /// projection on the current facet). No-op when dir has no component there.
  /// \param dir  a direction of R^N
  void aim(const Vec& dir);
  /// Back to the state before the last recorded action (no-op without one).
  void undo();
  /// Forward again to the state an undo() left (no-op without one).
  void redo();
  /// Back to the start position, no 4D rotation, default view.
  void reset();
  /// 4D rolling ball: rotate the displayed object in the plane of screen axis `axis`
  /// (0 = x, 1 = y, 2 = z) and the hidden axis w, by `radians`.
  /// \param axis     the screen axis, 0..2
  /// \param radians  the angle
  void rotate4(int axis, double radians);
  /// Rotate the displayed object in the view plane of axes a, b (turning a towards b) by
  /// `radians` (`rotate4 AB DEG`; parse_axis_pair names the axes). No-op unless
  /// 0 ≤ a, b < N, a ≠ b, and one of them is hidden (≥ 3).
  /// \param a        the axis turned
  /// \param b        the axis it turns towards
  /// \param radians  the angle
  void rotate_axes(int a, int b, double radians);
  /// N-D rolling ball (§5; walk::rolling_ball_nd): a drag on the screen axes (x, y[, z]) of
  /// radius ball_px rolls the hidden axis hidden_axis() towards the drag direction.
  /// \param drag     the drag in pixels on the screen axes
  /// \param ball_px  the ball's radius in pixels
  void roll4(const Vec& drag, double ball_px);
  /// The hidden axis of the N-D rolling ball: 3 (w) by default, any of 3..N−1.
  /// \return the axis, 3..N−1
  int hidden_axis() const { return hidden_axis_; }
  /// Choose the hidden axis the N-D rolling ball rolls into view.
  /// \param k  the axis, 3..N−1
  void set_hidden_axis(int k) { hidden_axis_ = k; }
  /// Snap the 4D orientation back to the walker's maximal projection.
  void reset4() { view4_ = Mat(); }
  /// Rolling ball of the global inset (3D), a drag of (dx, dy) pixels (dy up) on a ball of
  /// radius ball_px.
  /// \param dx       the drag right, in pixels
  /// \param dy       the drag up, in pixels
  /// \param ball_px  the ball's radius in pixels
  void turn_global(double dx, double dy, double ball_px);
  /// Trace a family of geodesics from P with the walker's settings (walk::Walker::family) and
  /// keep it for drawing, replacing the last one.
  /// \param fan                a fan (true) or parallel lines (false)
  /// \param count              number of geodesics
  /// \param spread_or_spacing  fan: the spread in degrees; parallel: the spacing
  /// \param length             the length of each geodesic
  /// \throw as walk::Walker::family
  void set_family(bool fan, int count, double spread_or_spacing, double length);
  /// Drop the family.
  void clear_family();

  /// Advance animations by dt seconds. \return true while a transition is running.
  /// \param dt  seconds since the last call
  bool update(double dt);
  /// \return whether a transition is running
  bool animating() const { return anim_t_ < 1.0; }

  // ---- what to draw
  /// \return the walking view's frame (animated), face and marker
  render::SceneState walking_scene() const;
  /// \return the global inset's frame, face and marker
  render::SceneState global_scene() const;
  /// \return the walking view's projection and camera
  render::ViewOptions walking_view() const;
  /// \return the global inset's projection and camera
  render::ViewOptions global_view() const;
  /// \return what the walking view draws, from the settings
  render::DrawOptions walking_draw() const;
  /// \return what the global inset draws
  render::DrawOptions global_draw() const;
  /// \return the walker's trail
  const render::Polyline& trail() const { return trail_; }
  /// \return the family's paths (empty without one)
  const std::vector<render::Polyline>& family_paths() const { return family_; }
  /// Incremented whenever the trail or the family changed (renderer re-uploads then).
  /// \return the trail's version
  unsigned long trail_version() const { return trail_version_; }
  /// Incremented whenever the family changed.
  /// \return the family's version
  unsigned long family_version() const { return family_version_; }
  /// Incremented whenever another mesh was opened.
  /// \return the mesh's version
  unsigned long mesh_version() const { return mesh_version_; }
  /// A 3-manifold's cut-away or slice (Settings::volume_view) around the displayed walker: the
  /// surface the walking view shows instead of the volume; null for the whole volume, for
  /// other meshes and without a walker. Computed again only when the walker, the frame or
  /// the settings of the cut change (then cut_version() changes).
  /// \return the cut surface, or nullptr when none is shown
  const render::CutSurface* cut_surface() const;
  /// Incremented whenever the cut surface was computed again.
  /// \return the cut surface's version
  unsigned long cut_version() const { return cut_.version; }

  // ---- view state as JSON (copy/paste)
  /// The view state (mesh, walker, frame, settings) as JSON, for copy and paste.
  /// \return the state object
  nlohmann::json state_json() const;
  /// \throw ParseError("view state", 0, why) on a malformed state
  /// \param j  a state from state_json()
  void apply_state_json(const nlohmann::json& j);
  /// \return state_json() as indented text
  std::string state_string() const;
  /// Apply a state pasted as text.
  /// \param s  the JSON text of a state
  /// \throw ParseError("view state", 0, why) for text that is not JSON, or as apply_state_json()
  void apply_state_string(const std::string& s);

  /// Run one script command. Commands that need the display (screenshot) call `screenshot`.
  /// \return number of frames the command asks to be shown (walk: STEPS; frames: N; else 1)
  /// \throw ParseError(file, line, ...) for out-of-range values
  /// \param c            the command
  /// \param file         the script's name, for messages
  /// \param screenshot   writes a screenshot to the file `screenshot FILE` names (given ""
  ///                     without FILE: the caller picks one); may be empty
  /// \param frame_done   called after each frame a command shows (may be empty)
  int run(const ScriptCommand& c, const std::string& file,
          const std::function<void(const std::string&)>& screenshot,
          const std::function<void()>& frame_done);

  /// One-line status (position, face, mode) for the panel and logs.
  /// \return the line
  std::string status() const;

 private:
  void build_walker();
  void restore(const walk::Walker::State& s);
  /// Place the walker; in R^3 the start facet is seen from outside the object.
  void place_walker(const walk::SimplexPoint& p);
  void push_history();
  void restart_animation(const ViewFrame& before);
  ViewFrame displayed_frame() const;
  /// The inset's turn at the start: oblique, the object not edge-on (render/oblique.hpp).
  Mat3 first_global_turn() const;
  /// The walking view's distance at the start: the walker's neighbourhood and the object it
  /// belongs to around it (near the distance that shows the object whole; kOpening* in
  /// session.cpp).
  double opening_distance() const;

  std::string spec_;
  OpenOptions open_options_;
  std::shared_ptr<const walk::Walkable> walkable_;  ///< outlives every walker built on it
  std::optional<walk::Walker> walker_;
  walk::Walker::State start_;             ///< where reset() goes back to
  std::deque<walk::Walker::State> undo_;  ///< oldest first; a step drops the oldest in O(1)
  std::vector<walk::Walker::State> redo_;
  Vec centroid_;
  render::Polyline trail_;
  std::vector<render::Polyline> family_;
  unsigned long trail_version_ = 0, family_version_ = 0, mesh_version_ = 0;
  Mat view4_;  ///< 4D rolling ball (view coordinates, applied left); empty = identity
  Mat3 global_turn_ = Mat3::Identity();
  int hidden_axis_ = 3;     ///< axis the N-D rolling ball rolls into view
  ViewFrame static_frame_;  ///< for meshes without a walker
  // animation of the last transition
  ViewFrame anim_from_;
  double anim_t_ = 1.0;
  bool anim_walker_ = false;  ///< animate with the walker's own transitions
  Vec center_;
  double radius_ = 1.0;
  struct InsetFit {  ///< the inset's camera distance and what it was fitted for
    Mat rotation;
    double eye4 = 0;
    render::Projection4D projection = render::Projection4D::kPerspective;
    unsigned long mesh_version = ~0ul;
    double distance = 2.9;
  };
  mutable InsetFit inset_fit_;
  struct CutCache {  ///< the cut surface and what it was computed for
    Vec origin;
    Mat rotation;
    VolumeView view = VolumeView::kWhole;
    render::CutShape shape = render::CutShape::kBall;
    double radius = -1;
    Index start = -1;
    unsigned long mesh_version = ~0ul;
    render::CutSurface surface;
    unsigned long version = 0;
  };
  mutable CutCache cut_;
};

/// The trail's colour over a depth-coloured surface: a hue no colour map uses.
inline constexpr render::Rgba kTrailOnDepthColor{0.05f, 0.62f, 0.22f, 1.0f};

/// Maximum undo history length.
inline constexpr size_t kMaxHistory = 512;

}  // namespace sw::app
