#pragma once
/// \file trace_oracle.hpp
/// Input decoding and oracle of the fuzz_trace target (also replayed by the tests): the
/// arguments of `spacewalk trace` — a shape spec, a start (face + barycentrics), a direction
/// angle, a length and the policy flags — go to shapes::make_shape and walk::trace_geodesic.
///
/// Input: two lines of text.
///   line 1: a shape spec, e.g. `torus:R=1,r=0.4,res=16x8`
///   line 2: `FACE B0 B1 B2 ANGLE_DEG LENGTH FLAGS` (FLAGS bit 0: smooth mode, bit 1: reflect
///           at boundaries, bits 2-3: N-D strategy 1..3)
/// Bad specs and starts must be refused with ArgumentError (MeshError for a shape that is
/// not a surface); an accepted walk must end on the mesh, with finite numbers, walked length
/// <= requested (== unless it stopped early), and an orthonormal view frame.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/trace.hpp>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_oracle.hpp"

namespace sw::fuzz {

/// Walks stay cheap: at most this arc length (times the shape's scale, about 1).
inline constexpr double kMaxTraceLength = 20.0;
/// Shape specs with a number of 3 or more digits are skipped (res=999x999 would take seconds
/// per input; the resolution bound itself is make_shape's job and tested in test_shapes).
inline bool spec_is_cheap(std::string_view spec) {
  int run = 0;
  for (char c : spec) {
    run = std::isdigit(static_cast<unsigned char>(c)) ? run + 1 : 0;
    if (run >= 3) return false;
  }
  return spec.size() < 200;
}

/// Larger generated meshes are skipped: their set-up (build, tangent field) would dominate.
inline constexpr Index kMaxTraceSimplices = 5000;

/// Tolerance of the trace oracle's geometric checks (relative to the shape's size ~1).
inline constexpr double kTraceCheckTol = 1e-7;

/// A generated surface with its walking structures, built and checked once per spec: the
/// fuzzer mostly mutates the start and flags of line 2, and rebuilding the shape and its
/// tangent field for each of those inputs made the target run at ~1 input per second.
struct Prepared {
  SimplicialComplex complex;
  std::unique_ptr<walk::WalkMesh> wm;
  std::unique_ptr<walk::TangentField> tangents;
};

/// Specs kept at most (then the cache starts over): bounds the memory of a long campaign.
inline constexpr size_t kMaxPreparedShapes = 64;

/// The prepared surface of `spec`, or nullptr when the spec is refused (ArgumentError), is
/// too large, or is not a surface. Checks the generated data and complex the first time.
inline const Prepared* prepared_shape(const std::string& spec) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  if (auto it = cache.find(spec); it != cache.end()) return it->second.get();
  if (cache.size() >= kMaxPreparedShapes) cache.clear();
  std::unique_ptr<Prepared>& slot = cache[spec];
  MeshData data;
  try {
    data = shapes::make_shape(spec);
  } catch (const ArgumentError&) {
    return nullptr;
  }
  const std::string who = "trace on '" + spec + "'";
  check_mesh_data(data, who);
  if (data.num_simplices() > kMaxTraceSimplices) return nullptr;
  auto p = std::make_unique<Prepared>();
  try {
    p->complex = SimplicialComplex::build(std::move(data));
  } catch (const MeshError& e) {
    fail(who + ": a built-in shape does not build: " + e.what());
  }
  if (auto problems = validate(p->complex); !problems.empty())
    fail(who + ": validate: " + problems.front());
  if (p->complex.simplex_dimension() != 2) return nullptr;
  p->wm = std::make_unique<walk::WalkMesh>(p->complex);
  try {
    p->tangents = std::make_unique<walk::TangentField>(*p->wm);
  } catch (const ArgumentError&) {
    // no tangent field: smooth-mode inputs are then refused by trace_geodesic
  }
  slot = std::move(p);
  return slot.get();
}

inline void check_trace_input(std::string_view bytes) {
  const auto nl = bytes.find('\n');
  if (nl == std::string_view::npos) return;
  const std::string spec(bytes.substr(0, nl));
  if (!spec_is_cheap(spec)) return;
  std::istringstream args{std::string(bytes.substr(nl + 1))};
  long long face = 0;
  double b0 = 0, b1 = 0, b2 = 0, angle = 0, length = 0;
  unsigned flags = 0;
  if (!(args >> face >> b0 >> b1 >> b2 >> angle >> length >> flags)) return;
  if (std::isfinite(length) && std::abs(length) > kMaxTraceLength) return;

  const Prepared* prep = prepared_shape(spec);
  if (!prep) return;
  const std::string who = "trace on '" + spec + "'";
  const SimplicialComplex& c = prep->complex;
  const walk::WalkMesh& wm = *prep->wm;
  walk::SurfacePoint start;
  if (face < -(1LL << 31) || face >= (1LL << 31)) return;
  start.face = Index(face);  // out-of-range faces must be refused with ArgumentError
  start.bary = Vec3(b0, b1, b2);
  walk::TraceOptions opt;
  opt.length = length;
  opt.mode = (flags & 1) ? walk::FrameMode::kSmooth : walk::FrameMode::kFacet;
  opt.walk.boundary = (flags & 2) ? walk::BoundaryPolicy::kReflect : walk::BoundaryPolicy::kStop;
  opt.strategy = walk::NdStrategy(1 + int((flags >> 2) & 3) % 3);
  opt.walk.max_crossings = 100000;
  walk::TraceResult r;
  try {
    const double a = angle * M_PI / 180.0;
    r = walk::trace_geodesic(wm, start, walk::WalkMesh::direction_at_angle(a), opt,
                             prep->tangents.get());
  } catch (const ArgumentError&) {
    return;
  }
  // The walk must end on the mesh, where its end point says.
  if (r.end.simplex < 0 || r.end.simplex >= c.num_simplices())
    fail(who + ": end face out of range");
  const double s = r.end.bary.sum();
  if (!(std::abs(s - 1) < kTraceCheckTol) || !(r.end.bary.minCoeff() > -kTraceCheckTol))
    fail(who + ": end barycentrics off the face");
  if (!((r.end_point - wm.point(surface_point(r.end))).norm() < kTraceCheckTol))
    fail(who + ": end point is not the end surface point");
  if (!r.end_point.allFinite() || !r.end_direction.allFinite()) fail(who + ": non-finite end");
  for (const auto& p : r.path)
    if (!p.allFinite()) fail(who + ": non-finite path point");
  if (!(r.length <= r.requested_length * (1 + kTraceCheckTol) + kTraceCheckTol))
    fail(who + ": walked more than requested");
  if (r.stopped == walk::StopReason::kLength &&
      !(std::abs(r.length - r.requested_length) <= kTraceCheckTol * (1 + r.requested_length)))
    fail(who + ": stopped for length before reaching it");
  if (r.has_frame && !(orthonormality_error(r.frame.rotation) < 1e-10))
    fail(who + ": view frame not orthonormal");
}

}  // namespace sw::fuzz
