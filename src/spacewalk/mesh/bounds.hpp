#pragma once
/// \file bounds.hpp
/// The size of a complex as the views and the haptic workspace scale by it.
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>

namespace sw {

/// A sphere around every vertex: centred on the bounding box, radius the distance to the
/// farthest vertex.
struct BoundingSphere {
  Vec center;           ///< N coordinates (zeros for a complex without vertices)
  double radius = 1.0;  ///< > 0 (1 when every vertex is at the centre)
};

/// The bounding sphere of c's vertices. O(V N).
/// \param c  the complex
/// \return its bounding sphere (centre zeros and radius 1 for a complex without vertices)
BoundingSphere bounding_sphere(const SimplicialComplex& c);

}  // namespace sw
