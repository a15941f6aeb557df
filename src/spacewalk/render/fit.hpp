#pragma once
/// \file fit.hpp
/// How far the 3D camera must stand to show a whole object: computed on the CPU from the
/// vertices, through the same projection chain as the shaders (view.hpp), so that a front end
/// without a renderer (the viewer's session, a script) frames a picture as the renderer would.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/render/view.hpp>

namespace sw::render {

/// The camera distance, in object radii, at which every vertex of `mesh` seen through frame `f`
/// and view `v` lies inside the image, `margin` of each half-image left free.
/// \param mesh    the object
/// \param f       the view frame
/// \param v       the projection and camera (its distance is the fallback)
/// \param radius  the object radius (bounding sphere, mesh units), > 0
/// \param aspect  image width / height, > 0
/// \param margin  the fraction of each half-image left free
/// \return v.distance when the frame does not match the mesh (another dimension) or the mesh
///         has no vertices
double fit_distance(const SimplicialComplex& mesh, const ViewFrame& f, const ViewOptions& v,
                    double radius, double aspect, double margin = 0.05);

/// A camera distance, in object radii, that shows the whole object under every 3D turn: the
/// projected vertices' bounding sphere fits the image's shorter side (`margin` left free).
/// Turning the object (a rolling ball) then never zooms the picture.
/// \param mesh    the object
/// \param f       the view frame
/// \param v       the projection and camera (its distance is the fallback)
/// \param radius  the object radius (bounding sphere, mesh units), > 0
/// \param aspect  image width / height, > 0
/// \param margin  the fraction of the shorter half-side left free
/// \return the distance in object radii; v.distance as fit_distance() falls back
double fit_distance_any_turn(const SimplicialComplex& mesh, const ViewFrame& f,
                             const ViewOptions& v, double radius, double aspect,
                             double margin = 0.05);

}  // namespace sw::render
