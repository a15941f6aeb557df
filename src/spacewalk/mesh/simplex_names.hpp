#pragma once
/// \file simplex_names.hpp
/// The words for a K-simplex and a K-dimensional complex, for messages and status lines:
/// a curve is made of segments, a surface of triangles, a 3-manifold of tetrahedra.
namespace sw {

/// "point", "segment", "triangle", "tetrahedron" for K = 0..3; "simplex" for any other K.
/// \param k  the simplex dimension K
/// \return the noun, a static string
inline const char* simplex_noun(int k) {
  static const char* const kNouns[] = {"point", "segment", "triangle", "tetrahedron"};
  return k >= 0 && k <= 3 ? kNouns[k] : "simplex";
}

/// The plural of simplex_noun ("simplices" for K outside 0..3).
/// \param k  the simplex dimension K
/// \return the plural noun, a static string
inline const char* simplex_plural(int k) {
  static const char* const kNouns[] = {"points", "segments", "triangles", "tetrahedra"};
  return k >= 0 && k <= 3 ? kNouns[k] : "simplices";
}

/// What a complex of K-simplices is: "point set", "curve", "surface", "3-manifold" for
/// K = 0..3; "complex" for any other K.
/// \param k  the simplex dimension K
/// \return the noun, a static string
inline const char* complex_noun(int k) {
  static const char* const kNouns[] = {"point set", "curve", "surface", "3-manifold"};
  return k >= 0 && k <= 3 ? kNouns[k] : "complex";
}

}  // namespace sw
