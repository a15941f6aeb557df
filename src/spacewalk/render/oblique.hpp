#pragma once
/// \file oblique.hpp
/// A 3D turn that shows a whole object obliquely and not edge-on: how much of the picture the
/// object covers under a turn, and the turn a first view of it uses.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/render/view.hpp>

namespace sw::render {

/// A first view must cover at least this fraction of its bounding box's largest face.
inline constexpr double kMinCoverage = 0.25;

/// How much of the picture the object covers when the projection volume is turned by `turn`
/// and looked at along the gaze (orthographically): the area of the projected simplices'
/// union (for a curve, of its projection's convex hull) over the largest face of the
/// projected object's bounding box in the projection volume. A flat object seen edge-on gives
/// about 0; a cube seen along an axis 1.
/// \param mesh    the object
/// \param f  the view frame (4D → 3D through v's projection and eye distance)
/// \param v       the projection and eye distance
/// \param radius  the object radius (mesh units), > 0
/// \param turn    the 3D turn of the projection volume
/// \return 0 for an empty mesh or a frame of another dimension
double coverage(const SimplicialComplex& mesh, const ViewFrame& f, const ViewOptions& v,
                double radius, const Mat3& turn);

/// The turn of a first view of a whole object: default_turn() when it covers kMinCoverage
/// (coverage), else the turn among a fixed set of oblique ones that covers most.
/// \param mesh    the object
/// \param f       the view frame
/// \param v       the projection and eye distance
/// \param radius  the object radius (mesh units), > 0
/// \return the turn
Mat3 oblique_turn(const SimplicialComplex& mesh, const ViewFrame& f, const ViewOptions& v,
                  double radius);

}  // namespace sw::render
