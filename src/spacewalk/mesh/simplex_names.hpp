#pragma once
/// \file simplex_names.hpp
/// The words for a K-simplex and a K-dimensional complex, for messages and status lines:
/// a curve is made of segments, a surface of triangles, a 3-manifold of tetrahedra.
#include <algorithm>

namespace sw {

/// "point", "segment", "triangle", "tetrahedron" for K = 0..3 (K is clamped to that range).
inline const char* simplex_noun(int k) {
  static const char* const kNouns[] = {"point", "segment", "triangle", "tetrahedron"};
  return kNouns[std::clamp(k, 0, 3)];
}

/// The plural of simplex_noun.
inline const char* simplex_plural(int k) {
  static const char* const kNouns[] = {"points", "segments", "triangles", "tetrahedra"};
  return kNouns[std::clamp(k, 0, 3)];
}

/// What a complex of K-simplices is: "point set", "curve", "surface", "3-manifold".
inline const char* complex_noun(int k) {
  static const char* const kNouns[] = {"point set", "curve", "surface", "3-manifold"};
  return kNouns[std::clamp(k, 0, 3)];
}

}  // namespace sw
