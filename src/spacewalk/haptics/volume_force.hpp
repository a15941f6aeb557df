#pragma once
/// \file volume_force.hpp
/// The haptic force model of §5 for 3-manifolds (K = 3): "the probe moves in 3 dimensions
/// inside the projection volume". The walker's frame puts P's tetrahedron in view x, y, z, so
/// the projection volume *is* P's neighbourhood in the manifold, and a probe inside it feels
/// nothing: there is no surface to press on. What can be felt is the manifold's **boundary**.
///
/// The probe's view offset o from P is read through the exponential map: the point of the
/// manifold it stands for is the end of the straightest line from P of length |o| in the
/// direction o (the 3-manifold walker, walk/volume.hpp), so it follows the manifold in R^N,
/// not its projection. When that walk reaches a boundary facet after a length l < |o|, the
/// probe has left the manifold there: the contact point is B = l·ô, the facet's outward
/// normal n is carried back to P's view by the walker's frame (its rows x, y, z follow the
/// walk), the god-object proxy is the probe's projection onto the facet's plane (kept inside),
/// and the force is k·(proxy − probe) = −k·d·n with d = (o − B)·n > 0 the penetration, minus
/// damping along n, clamped. The proxy must itself be reachable: a walk from P to it that
/// meets a further boundary facet first (beyond a convex edge or corner of the boundary) adds
/// that facet to the constraints, and the probe is projected onto all of them (the corner's
/// cone), so the proxy stays inside the manifold. Where a walk stops on a boundary edge or
/// vertex, every boundary facet of the last tetrahedron through that point is a constraint;
/// when that tetrahedron has none there, the approach direction stands in for the normal.
///
/// Only the **barrier** is meaningful: a cage holds the probe to a surface, and a 3-manifold
/// fills the volume, so `Constraint::kCage` is refused.
///
/// **Static mode**: P fixed; the probe feels the boundary within `radius` of P (nothing
/// beyond it). **Dynamic mode**: the probe's offset o (3 components) sets the walk velocity
/// gain · (|o| − dead zone) along o; P moves along the straightest line of the manifold
/// (Walker::step3) and stops on the boundary; the boundary ahead of P, within |o|, is felt.
///
/// The walks from P are answered from P's neighbourhood developed into P's view space
/// (haptics/detail/development.hpp), carried from tick to tick: the same lines the walker
/// would walk, a few dot products per facet, each tetrahedron developed once while P stays in
/// its tetrahedron; lines through an edge or a vertex of the complex, or within round-off of
/// one, go to the walker (use_development(false): the walker for every line, the reference).
///
/// Cost of a tick: one walk of length |o| (O(facets crossed)) and O(N²) for the frame.
#include <spacewalk/haptics/force.hpp>
#include <spacewalk/walk/volume.hpp>
#include <spacewalk/walk/walker.hpp>

#include <memory>

namespace sw::haptics {

namespace detail {
class Development;
}

/// \throw ArgumentError naming the first option out of range, or the cage (a 3-manifold has
///        no surface to hold the probe to)
/// \param o  the options
void validate_volume(const ForceOptions& o);

/// The force model of a 3-manifold (§5 for K = 3): the boundary is the barrier, found by
/// walking from P towards the probe; with the walker it drives.
class VolumeForceModel : public Model {
 public:
  /// \param vw     the 3-manifold (must outlive the model)
  /// \param start  P: tetrahedron and 4 barycentrics
  /// \throw ArgumentError on bad options (validate_volume) or start
  /// \param opt    the force model's options
  VolumeForceModel(const walk::VolumeWalker& vw, const walk::SimplexPoint& start,
                   const ForceOptions& opt = {});
  ~VolumeForceModel() override;

  const Contact& tick(const Vec3& probe, double dt) override;

  /// Walk from P along the view offset `offset` (its length) and report the boundary when
  /// the walk meets it first.
  /// \param[out] point   where the walk ended, view coordinates (l·ô)
  /// \param[out] where   the tetrahedron and barycentrics there
  /// \return the length walked before a boundary, or |offset| when none was met
  /// \param offset  the view offset from P (direction and length of the walk)
  double walk_towards(const Vec3& offset, Vec3& point, walk::SimplexPoint& where);

  /// Answer the lines from P from the carried development (default), or walk each with the
  /// 3-manifold walker (the search the development is tested against; same forces).
  /// \param on  true for the development, false for the walker
  void use_development(bool on);
  /// \return whether lines from P are answered from the development
  bool uses_development() const { return develop_; }
  /// Lines from P answered so far: from the development, and by the walker.
  struct Lines {
    long long developed = 0,  ///< answered from the development
        walked = 0;           ///< answered by walking
  };
  /// \return the lines from P answered so far, by each way
  const Lines& lines() const { return lines_; }

  const walk::Walker& walker() const override { return walker_; }
  /// The walker the model drives, for changing it between ticks.
  /// \return the model's walker
  walk::Walker& walker() { return walker_; }
  const ForceOptions& options() const override { return opt_; }
  /// \param o  the new options
  /// \throw ArgumentError as validate_volume() (nothing changes then)
  void set_options(const ForceOptions& o) override;
  const Contact& last() const override { return c_; }
  /// \pre f.origin is P and rows x, y, z span P's tetrahedron (the walker's invariant)
  /// \param f  the view frame
  void set_frame(const ViewFrame& f) override;
  void reset_velocity() override { have_prev_ = false; }

 private:
  const walk::VolumeWalker* vw_;
  ForceOptions opt_;
  walk::Walker walker_;
  Contact c_;
  Vec3 prev_probe_ = Vec3::Zero();
  bool have_prev_ = false;
  /// walk_towards without forgetting the constraints gathered so far this tick.
  double walk_from_p(const Vec3& offset, Vec3& point, walk::SimplexPoint& where);
  /// Add the boundary facets of scratch_'s tetrahedron through its point (at `at`, view).
  void collect(const Vec3& at, const Vec3& approach);
  /// One constraint: the plane through `at` with outward unit normal n (view coordinates).
  void add_constraint(const Vec3& at, const Vec3& n);
  /// The probe projected onto the constraint planes (alternating projections).
  Vec3 project(const Vec3& probe) const;
  static constexpr int kMaxConstraints = 6;
  walk::VolumeState scratch_;      // the walk from P, reused every tick
  int faces_ = 0;                  // boundary constraints met by the walks of this tick
  Vec3 normals_[kMaxConstraints];  // their outward normals, P's view coordinates
  Vec3 points_[kMaxConstraints];   // a point of each facet's plane, P's view coordinates
  walk::StopReason stopped_ = walk::StopReason::kLength;
  bool develop_ = true;
  std::unique_ptr<detail::Development> dev_;  // the carried development of P's neighbourhood
  Lines lines_;
};

}  // namespace sw::haptics
