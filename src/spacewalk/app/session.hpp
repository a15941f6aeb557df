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
  render::Orientation orientation = render::Orientation::kScreen;
  render::Shading shading = render::Shading::kFlat;
  render::Projection4D projection = render::Projection4D::kPerspective;
  /// depth: colour by 4D depth; set by open() to render::default_depth_color(N)
  bool surface = true, trail = true, depth = false, wireframe = false, tubes = false;
  bool inset = true, ui = true, marker = true;
  bool xray = true;       ///< face, trail and paths shown dimmed through the sheets that hide them
  double eye4 = 4.0;      ///< 4D eye distance, object radii
  double distance = 1.2;  ///< walking-view camera distance, object radii
  double anim_seconds = 0.25;  ///< duration of one transition (0 = instant)
  double speed = 0.25;         ///< keyboard walking speed, object radii per second
  double opacity = 1.0;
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

class Session {
 public:
  /// Open a mesh file or shape spec and place the walker at face 0's centre.
  /// \param open  how files are read and built (welding); kept for later open() calls
  /// \throw as sw::open_mesh
  explicit Session(const std::string& spec, const OpenOptions& open = {});
  ~Session();

  /// Replace the mesh (drop on the window, open from the panel). \throw as open_mesh
  void open(const std::string& spec);
  const SimplicialComplex& mesh() const { return walkable_->mesh(); }
  const std::string& spec() const { return spec_; }
  /// What is walked: the mesh and its walking data (shared: the haptic loop keeps the one it
  /// started on while the session opens another).
  const walk::Walkable& walkable() const { return *walkable_; }
  std::shared_ptr<const walk::Walkable> shared_walkable() const { return walkable_; }
  /// Whether the mesh is walked (false: shown only, e.g. every simplex degenerate).
  bool has_walker() const { return walker_.has_value(); }
  /// The library walker the session drives (null when the mesh is shown, not walked).
  const walk::Walker* walker() const { return walker_ ? &*walker_ : nullptr; }

  Settings settings;
  /// Apply changed settings to the walker (mode, strategy, the curve choices of §2); P stays.
  void apply_settings();
  /// Whether a positioning choice applies to this mesh (K, N) and the current settings.
  /// \return empty when it does; else why not, as one clause ("applies to facet mode on
  ///         surfaces in R^N, N >= 4; this surface lies in R^3")
  std::string inapplicable(Choice c) const;

  // ---- control (each records history for undo)
  /// Walk by dx in screen units (size 2, or 3 for 3-manifolds); push mode negates it.
  /// \throw BudgetError (nothing moves) for a step over settings.max_crossings
  void step(const Vec& dx);
  /// Refuse, before the first of them, steps adding up to dx (a script's `walk` line) whose
  /// crossings are estimated over settings.max_crossings. \throw BudgetError
  void check_walk(const Vec& dx) const;
  void place(Index face, const Vec& bary);
  /// Place the walker at the point of the surface nearest to ambient x (K = 2).
  void place_near(const Vec& x);
  void heading(double degrees);
  /// Turn the heading so that screen up points along the ambient direction `dir` (its
  /// projection on the current facet). No-op when dir has no component there.
  void aim(const Vec& dir);
  void undo();
  void redo();
  /// Back to the start position, no 4D rotation, default view.
  void reset();
  /// 4D rolling ball: rotate the displayed object in the plane of screen axis `axis`
  /// (0 = x, 1 = y, 2 = z) and the hidden axis w, by `radians`.
  void rotate4(int axis, double radians);
  /// Rotate the displayed object in the view plane of axes a, b (turning a towards b) by
  /// `radians` (`rotate4 AB DEG`; parse_axis_pair names the axes). No-op unless
  /// 0 ≤ a, b < N, a ≠ b, and one of them is hidden (≥ 3).
  void rotate_axes(int a, int b, double radians);
  /// N-D rolling ball (§5; walk::rolling_ball_nd): a drag on the screen axes (x, y[, z]) of
  /// radius ball_px rolls the hidden axis hidden_axis() towards the drag direction.
  void roll4(const Vec& drag, double ball_px);
  /// The hidden axis of the N-D rolling ball: 3 (w) by default, any of 3..N−1.
  int hidden_axis() const { return hidden_axis_; }
  void set_hidden_axis(int k) { hidden_axis_ = k; }
  /// Snap the 4D orientation back to the walker's maximal projection.
  void reset4() { view4_ = Mat(); }
  /// Rolling ball of the global inset (3D), a drag of (dx, dy) pixels (dy up) on a ball of
  /// radius ball_px.
  void turn_global(double dx, double dy, double ball_px);
  void set_family(bool fan, int count, double spread_or_spacing, double length);
  void clear_family();

  /// Advance animations by dt seconds. \return true while a transition is running.
  bool update(double dt);
  bool animating() const { return anim_t_ < 1.0; }

  // ---- what to draw
  render::SceneState walking_scene() const;
  render::SceneState global_scene() const;
  render::ViewOptions walking_view() const;
  render::ViewOptions global_view() const;
  render::DrawOptions walking_draw() const;
  render::DrawOptions global_draw() const;
  const render::Polyline& trail() const { return trail_; }
  const std::vector<render::Polyline>& family_paths() const { return family_; }
  /// Incremented whenever the trail or the family changed (renderer re-uploads then).
  unsigned long trail_version() const { return trail_version_; }
  unsigned long family_version() const { return family_version_; }
  unsigned long mesh_version() const { return mesh_version_; }

  // ---- view state as JSON (copy/paste)
  nlohmann::json state_json() const;
  /// \throw ParseError("view state", 0, why) on a malformed state
  void apply_state_json(const nlohmann::json& j);
  std::string state_string() const;
  void apply_state_string(const std::string& s);

  /// Run one script command. Commands that need the display (screenshot) call `screenshot`.
  /// \return number of frames the command asks to be shown (walk: STEPS; frames: N; else 1)
  /// \throw ParseError(file, line, ...) for out-of-range values
  int run(const ScriptCommand& c, const std::string& file,
          const std::function<void(const std::string&)>& screenshot,
          const std::function<void()>& frame_done);

  /// One-line status (position, face, mode) for the panel and logs.
  std::string status() const;

 private:
  void build_walker();
  void restore(const walk::Walker::State& s);
  /// Place the walker; in R^3 the start facet is seen from outside the object.
  void place_walker(const walk::SimplexPoint& p);
  void push_history();
  void restart_animation(const ViewFrame& before);
  ViewFrame displayed_frame() const;

  std::string spec_;
  OpenOptions open_options_;
  std::shared_ptr<const walk::Walkable> walkable_;  ///< outlives every walker built on it
  std::optional<walk::Walker> walker_;
  walk::Walker::State start_;  ///< where reset() goes back to
  std::vector<walk::Walker::State> undo_, redo_;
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
};

/// Maximum undo history length.
inline constexpr size_t kMaxHistory = 512;

}  // namespace sw::app
