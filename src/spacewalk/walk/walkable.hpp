#pragma once
/// \file walkable.hpp
/// One object for walking a complex of any K, asked by every front end (the command line,
/// the viewer's session and its scripts, the haptic loop, the Python module, a web page):
/// the mesh, its K, the walking data built once (WalkMesh, tangent field and vertex frames
/// on first use, the 3-manifold walker), and on top of them
///  - the rules of a request: start and direction (WalkRequest; the 5°/45° rule, NaN,
///    out-of-range simplices), which settings apply to this K, the length;
///  - the crossing budget (budget.hpp) of every call, estimated before any walking;
///  - trace(), family() and an interactive walker() for K = 1, 2 and 3, whose results know
///    the mesh they were walked on (their JSON, result_json.hpp, is the `spacewalk trace` /
///    `family` output).
/// Front ends turn their input (flags, keywords, script lines) into these requests and the
/// answers into their output; nothing outside walk/ assembles walking per K.
///
/// Example (any K):
/// \code
///   sw::walk::Walkable w(sw::open_mesh("torus"), "torus");
///   sw::walk::TraceRequest t;
///   t.start.simplex = 0;
///   t.start.barycentric = {1, 1, 1};
///   t.direction.angle_deg = 30;
///   t.length = 40;
///   const sw::walk::WalkResult r = w.trace(t);   // BudgetError when over the budget
///   std::cout << sw::walk::trace_to_json(r).dump(2);
/// \endcode
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/walk/budget.hpp>
#include <spacewalk/walk/cancel.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/mesh_record.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/vertex_frames.hpp>
#include <spacewalk/walk/vocabulary.hpp>
#include <spacewalk/walk/volume.hpp>
#include <spacewalk/walk/walker.hpp>

#include <nlohmann/json.hpp>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sw::walk {

/// How a front end writes the name of an option in its messages, from the option's word:
/// "start", "start-point", "direction", "angle", "length", "max-crossings", "mode",
/// "strategy", "boundary", "non-manifold", "curve-mode", "frenet", "nd-choice", "fan",
/// "parallel", "spread", "spacing", "threads" (the command line writes "--start", Python
/// "start" and "point").
using Spelling = std::string (*)(std::string_view word);
/// The word itself (scripts, the library's own messages).
/// \param word  an option's word
/// \return the word unchanged
std::string plain_spelling(std::string_view word);

/// Where a walk starts, as a user gives it: a simplex and its barycentrics, or a point.
struct StartRequest {
  std::optional<Index> simplex;     ///< simplex number (triangle, segment, tetrahedron)
  std::vector<double> barycentric;  ///< its K + 1 barycentrics (renormalised; a curve: t alone)
  std::vector<double> point;        ///< or an ambient point (K = 1, 2: the nearest point of
                                    ///< the complex; K = 3: the tetrahedron containing it)
  /// \return whether a simplex or a point was given
  bool given() const { return simplex.has_value() || !point.empty(); }
};

/// Which way a walk goes, as a user gives it.
struct DirectionRequest {
  /// Ambient vector: K = 2 projected onto the start triangle (a warning beyond
  /// kWarnDirectionTiltDeg out of its plane, refused beyond kMaxDirectionTiltDeg); K = 3
  /// projected onto the start tetrahedron; K = 1 the "up" of the projection plane (CurveStart).
  std::vector<double> direction;
  std::optional<double> angle_deg;  ///< K = 2: degrees in the start triangle (WalkMesh)
  /// \return whether a direction or an angle was given
  bool given() const { return !direction.empty() || angle_deg.has_value(); }
};

/// A --direction leaning further than this out of the start triangle's plane (degrees) is
/// warned about with its angle (a smooth tangent direction on a coarse mesh leans a few
/// degrees); beyond kMaxDirectionTiltDeg it is more normal than tangent and refused.
inline constexpr double kWarnDirectionTiltDeg = 5.0;
/// Degrees out of the start triangle's plane beyond which a direction is refused.
inline constexpr double kMaxDirectionTiltDeg = 45.0;

/// The settings of a walk (words: words.hpp). Unset: the default for the mesh's K; set where
/// it does not apply (curve options on a surface, reflect on a 3-manifold, …): refused.
struct WalkSettings {
  std::optional<FrameMode> mode;                  ///< K = 1 (facet, frames), K = 2
  std::optional<NdStrategy> strategy;             ///< K = 2
  std::optional<BoundaryPolicy> boundary;         ///< K = 2 (stop elsewhere)
  std::optional<NonManifoldPolicy> non_manifold;  ///< K = 2
  std::optional<CurveMode> curve_mode;            ///< K = 1 (default 3d-3d)
  std::optional<bool> frenet;                     ///< K = 1
  std::optional<int> nd_choice;                   ///< K = 1: 1, 2 or 3
};

/// A start resolved against the mesh: where and which way.
struct Origin {
  SimplexPoint at;           ///< simplex and K + 1 barycentrics, renormalised
  Vec2 layout = Vec2(1, 0);  ///< K = 2: unit direction in at.simplex's layout
  /// K = 1: the projection plane's up (CurveStart::up; may be empty); K = 3: the ambient
  /// direction (empty when none was given).
  Vec direction;
  std::vector<std::string> warnings;  ///< said to the user, walked anyway (the 5° rule)
};

/// One walk of any K (`spacewalk trace`).
struct TraceRequest {
  StartRequest start;          ///< where
  DirectionRequest direction;  ///< which way
  double length = 1.0;         ///< arc length (a curve walks backwards for a negative one)
  WalkSettings settings;       ///< unset: the defaults for the mesh's K
  bool frame = true;    ///< K = 2: track the view frame (the JSON's "frame"; K = 1, 3 always)
  bool frames = false;  ///< the view frame after every crossing
  bool path = true;     ///< record the path
  long long max_crossings = kDefaultMaxCrossings;  ///< the crossing budget of this walk
  const Cancel* cancel = nullptr;                  ///< stops the walk from outside
};

/// A family of walks from one start (`spacewalk family`, Figures 8–10): surfaces and
/// 3-manifolds. Fan: COUNT directions turned from the start direction towards the start
/// frame's y axis (surfaces: the tangent plane; 3-manifolds: rows x, y of the start frame,
/// x the direction), evenly all round for a spread of 360, else spread·(k/(COUNT−1) − ½).
/// Parallel: starts at geodesic distance (k − (COUNT−1)/2)·spacing along that y axis, each
/// heading the parallel-transported start direction.
struct FamilyRequest {
  /// start, direction, length, settings and the budget (of the whole family)
  TraceRequest trace;
  FamilyOptions::Kind kind = FamilyOptions::Kind::kFan;  ///< fan or parallel
  int count = 8;                                         ///< 1..kMaxFamilyCount
  double spread_deg = 360;                               ///< fan
  double spacing = 0;                                    ///< parallel (> 0)
  int threads = 0;                                       ///< 0 = all cores
};

/// The most members a family may have.
inline constexpr int kMaxFamilyCount = 1'000'000;

/// The walking of one complex for every front end (see the file comment): its data, the rules
/// of a request, the crossing budget and the walks. Const after construction: every method
/// may be called from several threads at once.
class Walkable {
 public:
  /// \param mesh      the complex (K = 1, 2 or 3)
  /// \param source    where it came from (file or spec; default: mesh.name()), as the
  ///                  results' MeshRecord names it
  /// \param spelling  how option names are written in this front end's messages
  /// \throw MeshError for a simplex dimension outside 1..3
  explicit Walkable(SimplicialComplex mesh, std::string source = {},
                    Spelling spelling = plain_spelling);
  /// Not copyable: walkers and results point into its data.
  Walkable(const Walkable&) = delete;
  /// Not assignable, as it is not copyable.
  Walkable& operator=(const Walkable&) = delete;
  /// Frees the complex and the walking data; no walker it made may outlive it.
  ~Walkable();

  /// \return the complex walked
  const SimplicialComplex& mesh() const { return mesh_; }
  /// \return K: 1 curve, 2 surface, 3 3-manifold
  int simplex_dimension() const { return mesh_.simplex_dimension(); }
  /// \return N, the ambient dimension
  int dimension() const { return mesh_.ambient_dimension(); }
  /// \return the mesh as the results record it (their `mesh`, the JSON's "mesh")
  const MeshRecord& record() const { return *record_; }
  /// \return "a curve", "a surface" or "a 3-manifold"
  const char* kind() const;
  /// \param word  an option's word ("start-point", "max-crossings", …)
  /// \return its name in this front end's messages
  std::string spell(std::string_view word) const { return spelling_(word); }

  // ---- the walking data, built once on first use (thread-safe) ---------------------------
  /// \return the surface layout (surface.hpp) \throw ArgumentError unless K = 2
  const WalkMesh& walk_mesh() const;
  /// \return the interpolated tangent planes (smooth mode, §4)
  /// \throw ArgumentError unless K = 2
  const TangentField& tangents() const;
  /// \return the vertex frames (frames mode, §4) \throw ArgumentError unless K = 1 or 2
  const VertexFrames& vertex_frames() const;
  /// \return the 3-manifold walker \throw ArgumentError unless K = 3 (and N >= 3)
  const VolumeWalker& volume() const;

  // ---- the rules --------------------------------------------------------------------------
  /// Refuse settings given where they do not apply.
  /// \param s  the settings (unset ones always pass)
  /// \throw ArgumentError naming the first setting that does not apply to this K (or a bad
  ///        value: nd_choice outside 1..3, frenet with 2d-tangent)
  void check_settings(const WalkSettings& s) const;
  /// \param s  the settings (unset ones take WalkerOptions' defaults)
  /// \return the options of an interactive walker with these settings
  /// \throw ArgumentError as check_settings
  WalkerOptions walker_options(const WalkSettings& s) const;
  /// Resolve a start and a direction.
  /// \param start           a simplex and its barycentrics, or a point
  /// \param dir             a direction or an angle (may be empty unless need_direction)
  /// \param need_direction  a trace needs one (K = 2, 3); a walker does not
  /// \return the simplex point and the heading; warnings for a direction walked with a lean
  /// \throw ArgumentError naming the option: both or neither of simplex and point, a simplex
  ///        out of range or degenerate, barycentrics of the wrong count, negative or not
  ///        finite, a point of the wrong size or in no tetrahedron, a direction of the wrong
  ///        size, zero, not finite, perpendicular to or more than kMaxDirectionTiltDeg out of
  ///        the start triangle, an angle off a surface
  Origin origin(const StartRequest& start, const DirectionRequest& dir, bool need_direction) const;
  /// \return the walker's default start: the centre of the first non-degenerate simplex,
  ///         heading along a surface's first edge
  /// \throw MeshError when every simplex is degenerate (or there is none)
  Origin default_origin() const;
  /// \param length  arc length of a walk
  /// \throw ArgumentError for a length that is not finite, or negative off a curve
  void check_length(double length) const;

  // ---- the crossing budget ----------------------------------------------------------------
  /// \return the crossings per unit of length of a straight walk, by Crofton's formula: a
  ///         line meets facets of total measure F spread through a body of measure V about
  ///         c·F/V times per unit length (K = 1: vertices per length; K = 2: (2/π)·interior
  ///         edge length/area; K = 3: ½·interior triangle area/volume), exact in the mean
  ///         over isotropic lines
  double crossing_density() const;
  /// \param s  the settings of the walk (boundary and non-manifold policies)
  /// \return whether a walk can end before its length: a boundary it stops at, an open
  ///         curve's end, a degenerate simplex, a non-manifold facet it stops at
  bool may_stop_early(const WalkSettings& s) const;
  /// Refuse a walk over its budget before walking it: the estimate (crossing_density ×
  /// length) against t.max_crossings; where the walk may stop early, a walk without path or
  /// frames held to the budget decides.
  /// \param t  the request
  /// \throw BudgetError, or as origin()
  void check_budget(const TraceRequest& t) const;
  /// check_budget(TraceRequest) for a whole family: the estimate sums the members' lengths and
  /// the parallel offsets. \param f  the request \throw BudgetError, or as family()
  void check_budget(const FamilyRequest& f) const;

  // ---- walking ----------------------------------------------------------------------------
  /// One walk (the `spacewalk trace` of every K).
  /// \param t         the request
  /// \param warnings  receives what the user should be told (may be null)
  /// \return the walk, its `mesh` set
  /// \throw ArgumentError (as origin, check_settings, check_length), BudgetError,
  ///        Cancelled
  WalkResult trace(const TraceRequest& t, std::vector<std::string>* warnings = nullptr) const;
  /// A family, kept (K = 2, 3).
  /// \param f         the request
  /// \param warnings  as trace()
  /// \return the members in order, the totals, its `mesh` set
  /// \throw ArgumentError for a curve, a count outside 1..kMaxFamilyCount, a spread or
  ///        spacing that is not finite (spacing <= 0), threads outside 0..1024, or as trace()
  FamilyResult family(const FamilyRequest& f, std::vector<std::string>* warnings = nullptr) const;
  /// A family written as it is traced: members in batches, each batch handed to `each` in
  /// order (trace_family_each); memory stays at one batch. The budget holds for the whole
  /// family, checked before walking and after every batch.
  /// \param f         the request
  /// \param each      receives the batches, on the calling thread
  /// \param batch     members per batch
  /// \param warnings  as trace()
  /// \return the totals (`paths` empty)
  /// \throw as family(), or whatever `each` throws
  FamilyResult family_each(const FamilyRequest& f, const FamilyBatch& each, int batch = 256,
                           std::vector<std::string>* warnings = nullptr) const;
  /// The paths of family() alone, as flat arrays (bulk.hpp's WalkPaths: what `family -o F.npz`
  /// writes and Python's family_arrays views): on a surface traced in bulk through the engine's
  /// lanes (trace_family_paths: the same points, faces, lengths, crossings and stop reasons as
  /// family(), bit for bit, a path being the same in every frame mode); on a 3-manifold the
  /// members of family() copied in. The same rules and budget as family(); no view frames.
  /// \param f         the request (f.trace.frame, frames and path are not looked at)
  /// \param out       the paths, member by member (cleared first)
  /// \param warnings  as trace()
  /// \return the totals (`paths` empty, `mesh` set)
  /// \throw as family()
  FamilyResult family_paths(const FamilyRequest& f, WalkPaths& out,
                            std::vector<std::string>* warnings = nullptr) const;
  /// family_paths() written as it is traced: the members in batches of `batch`, handed to
  /// `each` in order on the calling thread (one or more calls per batch) in arrays reused from
  /// batch to batch, so memory stays at one batch. The budget holds for the whole family,
  /// checked before walking and after every batch.
  /// \param f         the request (as family_paths)
  /// \param each      receives the members first, first + 1, … as flat arrays
  /// \param batch     members per batch
  /// \param warnings  as trace()
  /// \return the totals (`paths` empty)
  /// \throw as family(), or whatever `each` throws
  FamilyResult family_paths_each(const FamilyRequest& f, const FamilyPathsBatch& each,
                                 int batch = 256,
                                 std::vector<std::string>* warnings = nullptr) const;
  /// An interactive walker. It reads this object's data (which must outlive it) and builds
  /// the tangent field or the vertex frames when a mode first needs them; each step is held
  /// to opt.max_crossings (Walker::step). A 3-manifold walker given a direction heads screen
  /// up along it (its part in the start tetrahedron); a surface walker heads o.layout.
  /// \param o    where (origin() or default_origin())
  /// \param opt  its options (walker_options())
  /// \return the walker
  /// \throw ArgumentError as the Walker constructors, or for a direction given to a curve
  ///        walker (it follows the tangent)
  Walker walker(const Origin& o, WalkerOptions opt = {}) const;

 private:
  struct Data;
  /// check_budget with the start resolved.
  void check_budget_at(const TraceRequest& t, const Origin& o) const;
  void check_budget_at(const FamilyRequest& f, const Origin& o) const;
  /// \throw ArgumentError for a bad kind, count, spread, spacing or thread count
  void check_family(const FamilyRequest& f) const;
  /// A walk of the request without path or frames, held to its budget: whether it ends
  /// within it (a family: all its members together).
  bool dry_run_fits(const TraceRequest& t, const Origin& o) const;
  bool dry_run_fits(const FamilyRequest& f, const Origin& o) const;
  /// The engine's options of a surface walk of the request.
  TraceOptions surface_options(const TraceRequest& t) const;
  FamilyOptions family_options(const FamilyRequest& f) const;
  /// A family on a 3-manifold: kept (each = null) or handed out in batches.
  FamilyResult volume_family(const FamilyRequest& f, const Origin& o, const FamilyBatch* each,
                             int batch) const;
  /// The family of either K with the budget held after every batch.
  FamilyResult run_family(const FamilyRequest& f, const FamilyBatch* each, int batch,
                          std::vector<std::string>* warnings) const;
  /// family_paths (each = null: into `out`) or family_paths_each.
  FamilyResult run_family_paths(const FamilyRequest& f, WalkPaths* out,
                                const FamilyPathsBatch* each, int batch,
                                std::vector<std::string>* warnings) const;
  /// The rules of a family request and its budget before walking: the resolved start.
  Origin checked_family_origin(const FamilyRequest& f, std::vector<std::string>* warnings) const;
  std::string trace_what(double length) const;
  std::string family_what(const FamilyRequest& f) const;

  SimplicialComplex mesh_;
  std::shared_ptr<const MeshRecord> record_;
  Spelling spelling_;
  std::unique_ptr<Data> data_;
};

}  // namespace sw::walk
