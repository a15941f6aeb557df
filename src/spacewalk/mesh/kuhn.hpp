#pragma once
/// \file kuhn.hpp
/// The Kuhn (Freudenthal) split of a cube into 6 tetrahedra, for every tetrahedral grid
/// (the built-in 3-manifolds, the graphs of volume fields): the split is translation
/// invariant, so neighbouring cubes agree on their shared faces.
#include <spacewalk/core/linalg.hpp>

#include <vector>

namespace sw {

/// The 6 Kuhn tetrahedra of a cube whose corners are c[bits] (bit 0: +x, bit 1: +y,
/// bit 2: +z), appended to out: one per permutation π of the axes, the monotone path corner →
/// + e_π0 → + e_π1 → + e_π2 along the main diagonal, all with the orientation of the axes.
/// \param c    the cube's corners
/// \param out  receives 6 × 4 vertex indices
void kuhn_tetrahedra(const Index c[8], std::vector<Index>& out);

}  // namespace sw
