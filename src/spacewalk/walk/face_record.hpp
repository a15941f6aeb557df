#pragma once
/// \file face_record.hpp
/// The surface engine's per-face record (WalkMesh::Record): what a plain edge crossing reads,
/// packed into 40 bytes. WalkMesh hands it out read-only; its layout follows the engine's
/// inner loop and may change between versions.
#include <spacewalk/core/linalg.hpp>

#include <cstdint>

namespace sw::walk {

/// Layout of face (v0, v1, v2): v0 = (0,0), v1 = (l, 0), v2 = (x2, y2) with y2 > 0; per edge i
/// (opposite local vertex i) the neighbour across it and how the neighbour's vertices line
/// up, so a crossing touches no other array (no `simplex()` scans, no adjacency lookups).
struct FaceRecord {
  /// \var l
  /// length of edge v0 v1 (v1 lies at (l, 0))
  /// \var x2
  /// first layout coordinate of v2
  double l, x2, y2;  ///< y2: height of v2 over edge v0 v1; y2 = 0 marks a degenerate face
  /// Neighbour across edge i when a plain crossing can enter it (manifold interior edge,
  /// non-degenerate neighbour), else −1 (boundary, non-manifold, degenerate: the walk's
  /// general code decides).
  Index next[3];
  /// Bits 0–1: neighbor_facet(f, i) (the edge's local index j in the neighbour). Bit 2 set
  /// when local (i+1)%3 of this face is local (j+1)%3 of the neighbour, i.e. the two
  /// layouts run the shared edge the same way round: the edge map is a reflection
  /// (non-orientable surface, or inconsistently oriented input).
  std::uint8_t across[3];
  std::uint8_t unused = 0;  ///< padding to 40 bytes
};
static_assert(sizeof(FaceRecord) == 40, "one record per face, 40 bytes (memory budget)");

}  // namespace sw::walk
