#pragma once
/// \file words.hpp
/// The words of the walking settings, one table each (core/words.hpp), used by the command
/// line (`--mode`, `--boundary`, `--curve-mode`, …), the controller scripts, the Python module
/// and the view-state JSON.
#include <spacewalk/core/words.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/trace.hpp>

namespace sw::walk {

/// Frame mode: facet (§3), smooth (§4, interpolated tangent plane), frames (§4, vertex frames).
inline constexpr NameTable<FrameMode, 3> kModeNames = {
    {{FrameMode::kFacet, "facet"}, {FrameMode::kSmooth, "smooth"}, {FrameMode::kFrames, "frames"}}};
/// The N-D alternatives of §3, by their numbers in the paper (`--strategy 1|2|3`).
inline constexpr NameTable<NdStrategy, 3> kStrategyNames = {
    {{NdStrategy::kZWFirst, "1"}, {NdStrategy::kHingeFirst, "2"}, {NdStrategy::kGeodesic, "3"}}};
/// What a surface walk does at a boundary edge.
inline constexpr NameTable<BoundaryPolicy, 2> kBoundaryNames = {
    {{BoundaryPolicy::kStop, "stop"}, {BoundaryPolicy::kReflect, "reflect"}}};
/// What a surface walk does at a non-manifold edge.
inline constexpr NameTable<NonManifoldPolicy, 2> kNonManifoldNames = {
    {{NonManifoldPolicy::kLeastBend, "least-bend"}, {NonManifoldPolicy::kStop, "stop"}}};
/// Walk forward or push the manifold (§5).
inline constexpr NameTable<Control, 2> kControlNames = {
    {{Control::kWalk, "walk"}, {Control::kPush, "push"}}};
/// Curves: how the tangent comes back onto the screen line (§2).
inline constexpr NameTable<CurveMode, 4> kCurveModeNames = {
    {{CurveMode::kTangent2D, "2d-tangent"},
     {CurveMode::kTangent3DAdjust2D, "3d-2d"},
     {CurveMode::kTangent3DAdjust3D, "3d-3d"},
     {CurveMode::kScreen2D, "screen-2d"}}};

/// Families of geodesics (Figures 8–10): a fan from one start, or parallel lines.
inline constexpr NameTable<FamilyOptions::Kind, 2> kFamilyNames = {
    {{FamilyOptions::Kind::kFan, "fan"}, {FamilyOptions::Kind::kParallel, "parallel"}}};

}  // namespace sw::walk
