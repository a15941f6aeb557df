#pragma once
/// \file words.hpp
/// The words of the drawing settings (core/words.hpp), shared by the view-state JSON and the
/// controller scripts.
#include <spacewalk/core/words.hpp>
#include <spacewalk/render/renderer.hpp>

namespace sw::render {

inline constexpr NameTable<Orientation, 2> kOrientationNames = {
    {{Orientation::kScreen, "screen"}, {Orientation::kTreadmill, "treadmill"}}};
inline constexpr NameTable<Shading, 2> kShadingNames = {
    {{Shading::kFlat, "flat"}, {Shading::kSmooth, "smooth"}}};
inline constexpr NameTable<Projection4D, 2> kProjectionNames = {
    {{Projection4D::kPerspective, "perspective"}, {Projection4D::kOrthographic, "orthographic"}}};

}  // namespace sw::render
