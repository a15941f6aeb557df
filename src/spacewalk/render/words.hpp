#pragma once
/// \file words.hpp
/// The words of the drawing settings (core/words.hpp), shared by the view-state JSON and the
/// controller scripts.
#include <spacewalk/core/words.hpp>
#include <spacewalk/render/renderer.hpp>

namespace sw::render {

/// Screen or treadmill orientation of the walking view (§5).
inline constexpr NameTable<Orientation, 2> kOrientationNames = {
    {{Orientation::kScreen, "screen"}, {Orientation::kTreadmill, "treadmill"}}};
/// Flat or smooth shading.
inline constexpr NameTable<Shading, 2> kShadingNames = {
    {{Shading::kFlat, "flat"}, {Shading::kSmooth, "smooth"}}};
/// Perspective or orthographic 4D → 3D projection.
inline constexpr NameTable<Projection4D, 2> kProjectionNames = {
    {{Projection4D::kPerspective, "perspective"}, {Projection4D::kOrthographic, "orthographic"}}};

}  // namespace sw::render
