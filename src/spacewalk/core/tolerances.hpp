#pragma once
/// \file tolerances.hpp
/// Every geometric tolerance of spacewalk, named and documented in one place.
/// All are relative to a length scale where noted (usually the local edge length).

namespace sw::tol {

/// Relative tolerance (times the local edge length) below which a point on a path is
/// considered to hit a vertex, so the walker applies the straightest vertex rule
/// instead of crossing an edge at its very end.
inline constexpr double kVertexHit = 1e-9;

/// Relative tolerance for treating a point as lying on an edge / facet of a simplex
/// (barycentric coordinate magnitude).
inline constexpr double kBarycentricEps = 1e-12;

/// A simplex whose K-volume is below kDegenerate * (mean edge length)^K is degenerate.
inline constexpr double kDegenerate = 1e-14;

/// |sin| of an angle below which two unit vectors count as parallel inside the generic
/// rotation helpers (walk/rotation.hpp): a plane rotation by a smaller angle is skipped. It is
/// an absolute floor for vectors already known to be well conditioned; whether a hinge between
/// two facets is flat is decided by flat_hinge_tolerance() below.
inline constexpr double kParallel = 1e-15;

/// A hinge between two facets (§3: Â and B̂ perpendicular to the shared edge or triangle) is
/// flat, and no rotation takes place, when the sine of its bending angle is at most
/// kFlatHinge × κ, where κ = 1 + (coordinate scale) / (smallest height of the two simplices over
/// the shared facet). Â and B̂ are computed from vertex differences, whose rounding error is
/// relative to the coordinates' magnitude, and divided by the heights, so a bend computed from
/// a truly flat pair of facets is a few ε·κ (ε = 2.2e-16); 1e-12 leaves a factor of about a
/// thousand above that round-off while any bend a mesh means is far larger.
inline constexpr double kFlatHinge = 1e-12;

/// The flat-hinge tolerance never exceeds this sine (sliver simplices with κ beyond 1e6 still
/// bend above it), so a hinge bent by more is never treated as flat whatever the shapes.
inline constexpr double kFlatHingeMax = 1e-6;

/// The tolerance below which the sine of a hinge's bending angle (or one component of the
/// bending direction) is round-off, for simplices whose vertices lie within `coordinate_scale`
/// of the origin and whose smallest height over the shared facet is `min_height`.
/// \param coordinate_scale  largest |coordinate| (or norm) of the hinge's vertices, >= 0
/// \param min_height        smallest height of the two simplices over the shared facet, > 0
/// \return kFlatHinge·(1 + coordinate_scale / min_height), at most kFlatHingeMax (also for a
///         zero or non-finite height)
inline double flat_hinge_tolerance(double coordinate_scale, double min_height) {
  const double t = kFlatHinge * (1.0 + coordinate_scale / min_height);
  return t < kFlatHingeMax ? t : kFlatHingeMax;  // NaN and +inf fall to the cap as well
}

/// Floor of the default vertex-welding distance, relative to the bounding-box diagonal.
inline constexpr double kWeldRelative = 1e-9;

/// Default vertex-welding distance when welding is requested without a value, relative to
/// the mean edge length: files printed with 6 significant digits (Geomview's seams differ by
/// ~1e-6 of the size) weld, while the closest distinct vertices of a fine mesh, a sizeable
/// fraction of an edge apart, stay apart.
inline constexpr double kWeldEdgeRelative = 1e-3;

}  // namespace sw::tol
