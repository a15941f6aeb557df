#pragma once
/// \file scene_io.hpp
/// JSON inputs of `spacewalk render`: geodesic paths and view frames, in the formats the
/// walker's commands write (README: `spacewalk trace` / `spacewalk family` JSON).
///
/// Paths: a trace object `{"path": [[x1..xN], ...]}`, a family `{"paths": [trace, ...]}`, or
/// a bare array of polylines `[[[x1..xN], ...], ...]`.
/// Frame: `{"rotation": [[N rows]], "origin": [N], "face": F}` (a view-state file), or a
/// trace object: its `"frame"` (rows x, y, z, w, …) with origin `end.point` and face `end.face`.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/render/renderer.hpp>

#include <filesystem>
#include <vector>

namespace sw::render {

/// Upper bound on the points read from one paths file (so a hostile file cannot make the
/// renderer allocate without bound; 10^7 points ≈ 1 GB of doubles at N = 16).
inline constexpr size_t kMaxPathPoints = 10'000'000;

/// \throw ParseError(file, 0, why) on malformed JSON or inconsistent dimensions
/// Read the paths of a trace, family or polyline-array JSON file.
/// \param file  the file
/// \return one polyline per path, in the file's order
std::vector<Polyline> read_paths_json(const std::filesystem::path& file);

/// \param face  set to the frame's face, or -1 when the file has none
/// \throw ParseError on malformed JSON, a non-square or non-orthonormal rotation (max
///        |R Rᵀ − I| above kFrameFileOrthonormality), or an origin of the wrong length
/// Read a view frame from a view-state or trace JSON file.
/// \param file  the file
/// \return the frame (its rotation re-orthonormalised)
ViewFrame read_frame_json(const std::filesystem::path& file, Index& face);

/// Orthonormality a frame read from a file must have (JSON with ~17 significant digits
/// keeps 1e-15; hand-written frames with a few digits are re-orthonormalised when within this).
inline constexpr double kFrameFileOrthonormality = 1e-3;

/// Distinct colours for the members of a path family: twelve, then cycled.
/// \param i  the member's index
/// \return its colour
Rgba family_color(size_t i);

}  // namespace sw::render
