#pragma once
/// \file detail/development.hpp
/// The neighbourhood of P in a 3-manifold, unfolded into P's view space and kept from tick to
/// tick (VolumeForceModel's carried search structure). Not public API.
///
/// A straightest line from P crosses flat tetrahedra, and at each facet the walker turns the
/// next tetrahedron by the hinge rotation of Eq. (1) (walk/volume.hpp): in view coordinates
/// that is the *development* of the tetrahedra along the line — each one placed isometrically
/// against the facet it was entered through, on the far side — and the line is straight in it.
/// The developed tetrahedra are kept in a tree (a node per tetrahedron *per sequence* of
/// tetrahedra from P: a tetrahedron reached around a curved edge from two sides has two
/// developments), so a later line through the same tetrahedra costs a few dot products per
/// facet instead of the walker's rotations in R^N, and a new tetrahedron is developed once.
///
/// Decisions are the walker's: the same exit rule (kExitRate), the same barycentric carry
/// across a facet, a boundary facet stops the line. Anything the walker treats specially, or
/// where its choice could go the other way within round-off — an exit within kNearEdge of an
/// edge or vertex, a near-tie between two exit facets, a non-manifold or degenerate neighbour,
/// a stall — is left to the walker (Result::kUnsure), so every answer given here is the
/// walker's up to the rounding of the two computations.
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/walk/volume.hpp>

#include <cstdint>
#include <vector>

namespace sw::haptics::detail {

class Development {
 public:
  enum class Result { kLength, kBoundary, kUnsure };

  /// Where a line from P ended.
  struct Line {
    Result result = Result::kUnsure;
    double length = 0;  ///< walked (the full length for kLength)
    Index tet = 0;      ///< the tetrahedron it ended in
    Vec4 bary;          ///< barycentrics there
    Vec3 normal;        ///< kBoundary: outward unit normal of the facet, view coordinates
  };

  /// Barycentrics below this (relative) at a facet crossing, or exit times this close
  /// (relative), are left to the walker: well above its own tolerances (tol::kVertexHit,
  /// kExitRate), so the walker decides the same way in every case answered here.
  static constexpr double kNearEdge = 1e-7;
  /// Developed tetrahedra kept before the tree starts over (about 250 bytes each).
  static constexpr size_t kMaxNodes = size_t(1) << 16;

  /// Root the tree at P: tetrahedron `tet`, barycentrics `bary`, ambient point `origin`,
  /// view rows x, y, z of `rotation` (they span the tetrahedron's 3-space). Keeps the tree
  /// when it is already rooted there with the same rows (P moved inside its tetrahedron: only
  /// the start of the lines moves).
  void root(const walk::VolumeWalker& vw, Index tet, const Vec4& bary, const Vec& origin,
            const Mat& rotation);
  /// Forget the tree.
  void clear();

  /// The straightest line from P in view direction `u` (unit) of length `length`.
  /// \pre root() called
  Line line(const Vec3& u, double length);

  size_t nodes() const { return nodes_.size(); }

 private:
  struct Node {
    Index tet;
    Vec3 x[4];             ///< developed vertices, view coordinates of the tree's origin
    Vec3 g[4];             ///< gradients of the barycentrics in those coordinates
    std::int32_t next[4];  ///< node across facet i; kUnknown, or kNone (not developable)
    std::int8_t from[4];   ///< the parent's local index of each shared vertex (−1: the new one)
  };
  static constexpr std::int32_t kUnknown = -1, kNone = -2;
  std::int32_t develop(std::int32_t parent, int facet);
  bool finish(Node& n) const;
  /// Ambient point x (N coordinates) in the tree's view coordinates.
  Vec3 view(const double* x) const;

  const walk::VolumeWalker* vw_ = nullptr;
  std::vector<Node> nodes_;
  Index root_tet_ = -1;
  Vec root_origin_;            ///< P when the tree was rooted (ambient)
  Mat rows_;                   ///< rows x, y, z then (3 × N)
  Vec3 start_ = Vec3::Zero();  ///< P now, in the tree's coordinates
  Vec4 start_bary_;
  Vec pa_, e1_, e2_, dv_;  ///< develop()'s vectors in R^N, sized once per root
};

}  // namespace sw::haptics::detail
