#pragma once
/// \file names.hpp
/// The one table between the viewer's enumerated settings and their words, shared by the
/// view-state JSON and the controller scripts (so a saved state and a script agree).
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/frames.hpp>

#include <array>
#include <optional>
#include <string_view>
#include <utility>

namespace sw::app {

template <class E, size_t M = 2>
using NameTable = std::array<std::pair<E, std::string_view>, M>;

inline constexpr NameTable<render::Orientation> kOrientationNames = {
    {{render::Orientation::kScreen, "screen"}, {render::Orientation::kTreadmill, "treadmill"}}};
inline constexpr NameTable<render::Shading> kShadingNames = {
    {{render::Shading::kFlat, "flat"}, {render::Shading::kSmooth, "smooth"}}};
inline constexpr NameTable<render::Projection4D> kProjectionNames = {
    {{render::Projection4D::kPerspective, "perspective"},
     {render::Projection4D::kOrthographic, "orthographic"}}};
/// Frame mode: facet (§3), smooth (§4, interpolated tangent plane), frames (§4, vertex frames).
inline constexpr NameTable<walk::FrameMode, 3> kModeNames = {
    {{walk::FrameMode::kFacet, "facet"},
     {walk::FrameMode::kSmooth, "smooth"},
     {walk::FrameMode::kFrames, "frames"}}};

/// Curves: how the tangent comes back onto the screen line (§2; the words of `trace
/// --curve-mode`).
inline constexpr NameTable<walk::CurveMode, 4> kCurveModeNames = {
    {{walk::CurveMode::kTangent2D, "2d-tangent"},
     {walk::CurveMode::kTangent3DAdjust2D, "3d-2d"},
     {walk::CurveMode::kTangent3DAdjust3D, "3d-3d"},
     {walk::CurveMode::kScreen2D, "screen-2d"}}};

/// The word of a value (the table's first entry for a value it lacks).
template <class E, size_t M>
std::string_view name_of(const NameTable<E, M>& t, E v) {
  for (const auto& [e, n] : t)
    if (e == v) return n;
  return t[0].second;
}

/// The value of a word; none for a word the table lacks.
template <class E, size_t M>
std::optional<E> value_of(const NameTable<E, M>& t, std::string_view word) {
  for (const auto& [e, n] : t)
    if (n == word) return e;
  return std::nullopt;
}

}  // namespace sw::app
