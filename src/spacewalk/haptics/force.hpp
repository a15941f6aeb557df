#pragma once
/// \file force.hpp
/// The haptic force model of the paper's §5 ("Extension to haptic interfaces"): with a 3D
/// haptic probe, the surface in the walker's view becomes an impenetrable **barrier** or a
/// **cage** that constrains the probe to 2D.
///
/// Coordinates are the walker's view coordinates (sw::ViewFrame: rows x, y, z = gaze, w…;
/// origin P). The probe lives in the projection volume (x, y, z). The viewer's eye sits on
/// the −z side (the gaze points into the screen, "gravity pulling us in the gaze
/// direction"), so the free side of the surface is −z and a probe is *behind* the surface
/// when it is further along +z than the surface.
///
/// The surface under the probe is found by walking from P (so it follows the surface in R^N,
/// not its 3D projection): the proxy's surface point is the end of a straightest geodesic
/// from P whose end projects onto the probe's lateral (x, y) position (a few fixed-point
/// corrections of the geodesic's screen vector), mapped to view coordinates with P's frame.
/// The contact point is a god-object proxy (Zilles & Salisbury): the probe's projection onto
/// the surface's tangent plane there; force = stiffness · (proxy − probe) − damping · (normal
/// velocity), clamped to the device's maximum.
///
/// **Static mode**: the object stays fixed with P's facet maximally projected; the probe
/// feels a neighbourhood of lateral radius `radius` around P (nothing beyond it).
/// **Dynamic mode**: the probe's lateral displacement o sets the walk velocity
/// gain · (|o| − dead zone) along o (the walker re-orients every tick, §3), and the force is
/// that of the surface at the probe's offset, i.e. a short distance *ahead*, so slope and
/// shape changes are felt before the walker arrives.
///
/// Cost of a tick: a few walks of length |o| (O(facets crossed) each) and O(N) per walk;
/// nothing scales with the mesh.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/walk/walker.hpp>

namespace sw::haptics {

/// Static: the object is fixed, the probe feels P's neighbourhood. Dynamic: the probe drives.
enum class Mode { kStatic, kDynamic };
/// Barrier: one-sided (only a probe behind the surface is pushed out). Cage: two-sided (the
/// probe is held to the surface from both sides, motion constrained to 2D).
enum class Constraint { kBarrier, kCage };

/// "static" / "dynamic", "barrier" / "cage".
/// \param m  a mode
/// \return its word
const char* to_string(Mode m);
/// The word of a constraint: "barrier" or "cage".
/// \param c  a constraint
/// \return its word
const char* to_string(Constraint c);
/// \throw ArgumentError naming the accepted values
/// The mode of a word: "static" or "dynamic".
/// \param s  the word
/// \return the mode
Mode parse_mode(const std::string& s);
/// The constraint of a word: "barrier" or "cage".
/// \param s  the word
/// \return the constraint
/// \throw ArgumentError naming the accepted values
Constraint parse_constraint(const std::string& s);

/// Probe coordinates whose magnitude exceeds this (view units) are rejected as absurd: no
/// haptic workspace is a million object radii wide, and squaring them would overflow forces.
inline constexpr double kMaxProbeCoordinate = 1e6;
/// Relative lateral mismatch (to the probe's lateral offset) at which the proxy search stops.
inline constexpr double kProxyTolerance = 1e-10;
/// Projected facet normals shorter than this (relative to the facet's squared edge scale)
/// mean the facet is seen edge-on; the gaze axis is used as the normal instead.
inline constexpr double kEdgeOnNormal = 1e-12;

/// Parameters of the force model (view units: lengths in the mesh's units, forces in the
/// device's units, time in seconds).
struct ForceOptions {
  Mode mode = Mode::kStatic;  ///< static (P fixed) or dynamic (the probe drives P)
  Constraint constraint = Constraint::kBarrier;  ///< barrier (one-sided) or cage (two-sided)
  double stiffness = 800.0;                      ///< k: force per unit of penetration (> 0)
  double damping = 2.0;        ///< b: force per unit of normal speed while in contact (>= 0)
  double max_force = 8.0;      ///< clamp: the device's maximum force (> 0)
  double radius = 0.5;         ///< static mode: lateral neighbourhood radius (> 0)
  double gain = 1.0;           ///< dynamic mode: walk speed per unit lateral displacement (1/s)
  double dead_zone = 0.01;     ///< dynamic mode: lateral displacement below which P stays
  int proxy_iterations = 6;    ///< fixed-point corrections of the proxy search (>= 1)
  walk::WalkerOptions walker;  ///< how the model's walker walks (frame mode, policies)
};

/// \throw ArgumentError naming the first option out of range (or not finite)
/// \param o  the options
void validate(const ForceOptions& o);

/// What one tick computed (all vectors in view coordinates of the frame at the tick's end).
/// On a 3-manifold (VolumeForceModel): `surface` is the boundary point B where the walk from
/// P left the manifold, `normal` the unit direction of the penetration (the boundary's
/// outward normal at a facet), `depth` the penetration (>= 0), `in_range` the probe within the
/// radius (static) and `at` unused (`where` holds the tetrahedron).
struct Contact {
  Vec3 probe = Vec3::Zero();    ///< the probe position of the tick
  Vec3 proxy = Vec3::Zero();    ///< god-object: on the surface's tangent plane when touching
  Vec3 surface = Vec3::Zero();  ///< the surface point under the probe (first 3 view coords)
  Vec3 normal = Vec3::UnitZ();  ///< unit surface normal there, oriented along +z (into it)
  Vec3 force = Vec3::Zero();    ///< force to render on the probe (clamped)
  double depth = 0;             ///< (probe − surface)·normal: > 0 behind the surface
  bool in_range = false;        ///< a surface point exists under the probe (radius, boundary)
  bool touching = false;        ///< the constraint is active (force may still be ~0)
  bool clamped = false;         ///< |force| was limited to max_force
  walk::SurfacePoint at;        ///< the proxy's surface point (face, barycentrics; K = 2)
  /// The proxy's point for any K (K = 3: tetrahedron and 4 barycentrics).
  walk::SimplexPoint where;
  double speed = 0;  ///< dynamic mode: walk speed of this tick
};

/// \throw ArgumentError when the probe is not finite or beyond kMaxProbeCoordinate, or the
///        tick length is not > 0 (the messages every force model gives)
/// \param probe  the probe position, view coordinates
/// \param dt     the tick length in seconds
void check_tick(const Vec3& probe, double dt);

/// The force a touching contact renders (every force model): the spring k·(proxy − probe),
/// minus damping b·v_n along c.normal (v_n from the previous probe position, when there is
/// one), a barrier never pulling the probe in (no force along +c.normal), clamped to
/// o.max_force; sets c.force and c.clamped.
/// \param prev  the previous tick's probe position, or nullptr (no damping this tick)
/// \pre c.touching, c.proxy and the unit c.normal set; dt > 0
/// \param probe    the probe position of this tick
/// \param dt       the tick length in seconds
/// \param barrier  a barrier (one-sided; never pulls) rather than a cage
/// \param o        stiffness, damping and max_force
/// \param c        the contact; its force and clamped are set
void render_contact_force(const Vec3& probe, const Vec3* prev, double dt, bool barrier,
                          const ForceOptions& o, Contact& c);

/// What the servo loop drives: a force model on a surface (ForceModel) or on a 3-manifold
/// (VolumeForceModel, volume_force.hpp). One virtual call per tick, nothing per facet.
class Model {
 public:
  /// Models are owned by their callers and may be deleted through this base.
  virtual ~Model() = default;
  /// One servo tick: dynamic mode first moves P, then the force for `probe` is computed.
  /// \param probe  probe position in view coordinates
  /// \param dt     tick length in seconds (> 0)
  /// \throw ArgumentError as check_tick (the model is unchanged; a device must then be told
  ///        zero force)
  /// \return the contact (valid until the next call)
  virtual const Contact& tick(const Vec3& probe, double dt) = 0;
  /// The walker whose P and frame the model uses.
  /// \return the walker
  virtual const walk::Walker& walker() const = 0;
  /// \return the options in force
  virtual const ForceOptions& options() const = 0;
  /// Change options between ticks (validated; the walker keeps its state).
  /// \throw ArgumentError on bad options
  /// \param o  the new options
  virtual void set_options(const ForceOptions& o) = 0;
  /// The last tick's contact.
  /// \return the contact (a default Contact before the first tick)
  virtual const Contact& last() const = 0;
  /// Use `f` as P's view frame (e.g. the viewer's walking frame).
  /// \throw ArgumentError when f's dimension differs from the mesh's
  /// \param f  the view frame, origin at P
  virtual void set_frame(const ViewFrame& f) = 0;
  /// Forget the probe's previous position (no damping spike after a jump or a reset).
  virtual void reset_velocity() = 0;
};

/// The force model plus the walker it drives (its own copy: the caller's walker is untouched).
class ForceModel : public Model {
 public:
  /// \param wm       surface (must outlive the model)
  /// \param start    P at the start
  /// \param heading  unit direction in start.face's layout
  /// \throw ArgumentError on bad options or start
  /// \param opt      the force model's options
  ForceModel(const walk::WalkMesh& wm, const walk::SurfacePoint& start, const Vec2& heading,
             const ForceOptions& opt = {});

  /// One servo tick: dynamic mode first moves P, then the force for `probe` is computed.
  /// \param probe  probe position in view coordinates
  /// \param dt     tick length in seconds (> 0): velocity for damping, distance walked
  /// \throw ArgumentError when the probe is not finite or beyond kMaxProbeCoordinate (the
  ///        model is unchanged; a device must then be told zero force)
  /// \return the contact (valid until the next call)
  const Contact& tick(const Vec3& probe, double dt) override;

  /// The surface point under a lateral view offset (x, y) from P, walking from P.
  /// \param lateral  screen offset
  /// \param[out] surface  first three view coordinates of the surface point
  /// \param[out] normal   unit normal (+z oriented) of the facet there, in the projection
  /// \param[out] at       the surface point
  /// \return false when the walk stopped early (boundary): no surface under that offset
  bool surface_under(const Vec2& lateral, Vec3& surface, Vec3& normal, walk::SurfacePoint& at);

  /// \return the model's walker
  const walk::Walker& walker() const override { return walker_; }
  /// The walker the model drives, for changing it between ticks.
  /// \return the model's walker
  walk::Walker& walker() { return walker_; }
  /// \return the options in force
  const ForceOptions& options() const override { return opt_; }
  /// Change options between ticks (validated; the walker keeps its state).
  /// \param o  the new options
  /// \throw ArgumentError on bad options (nothing changes then)
  void set_options(const ForceOptions& o) override;
  /// \return the last tick's contact
  const Contact& last() const override { return c_; }
  /// Use `f` as P's view frame (e.g. the viewer's walking frame, so that the probe's view
  /// coordinates are the ones on screen).
  /// \pre f.origin is P and rows x, y span the tangent plane at P (the walker's invariant)
  /// \throw ArgumentError when f's dimension differs from the mesh's
  /// \param f  the view frame
  void set_frame(const ViewFrame& f) override;
  /// Forget the probe's previous position (no damping spike after a jump or a reset).
  void reset_velocity() override { have_prev_ = false; }

 private:
  void refresh_frame();  // cache P's frame rows 0..2 and the screen → layout map
  const walk::WalkMesh* wm_;
  ForceOptions opt_;
  walk::Walker walker_;
  Contact c_;
  Vec3 prev_probe_ = Vec3::Zero();
  bool have_prev_ = false;
  // Per-frame caches, reused every tick (no allocation on the servo path).
  Mat view3_;  // 3×N: rows x, y, z of the frame
  Vec origin_;
  Eigen::Matrix2d to_layout_;  // screen (x, y) → P's face layout
  Vec point_;                  // scratch: ambient point
  Vec diff_;                   // scratch
  walk::WalkStats stats_;
};

}  // namespace sw::haptics
