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

/// |sin| of the hinge angle below which Â and B̂ count as parallel (no rotation, §3).
inline constexpr double kParallel = 1e-15;

/// Floor of the default vertex-welding distance, relative to the bounding-box diagonal.
inline constexpr double kWeldRelative = 1e-9;

/// Default vertex-welding distance when welding is requested without a value, relative to
/// the mean edge length: files printed with 6 significant digits (Geomview's seams differ by
/// ~1e-6 of the size) weld, while the closest distinct vertices of a fine mesh, a sizeable
/// fraction of an edge apart, stay apart.
inline constexpr double kWeldEdgeRelative = 1e-3;

}  // namespace sw::tol
