// The rules of a walk request, for every front end (see walkable.hpp): which settings apply to
// which K, the start, the direction (the 5°/45° rule) and the length.
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/walkable.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/simplex_names.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sw::walk {
namespace {

/// Directions shorter than this, relative to the vector given, have no component in the
/// start simplex.
constexpr double kNoComponent = 1e-12;

Vec to_vec(const std::vector<double>& v) {
  return Eigen::Map<const Vec>(v.data(), Eigen::Index(v.size()));
}

}  // namespace

void Walkable::check_settings(const WalkSettings& s) const {
  const int k = simplex_dimension();
  const std::string& m = record_->source;
  const auto refuse = [&](const std::string& what, const std::string& why) {
    throw ArgumentError(fmt::format("{} does not apply here: {} is {}; {}", what, m, kind(), why));
  };
  if (k != 1) {
    for (const auto& [given, word] : {std::pair{s.curve_mode.has_value(), "curve-mode"},
                                      std::pair{s.frenet.has_value(), "frenet"},
                                      std::pair{s.nd_choice.has_value(), "nd-choice"}})
      if (given) refuse(spell(word), "it is a curve-only option");
  }
  if (k != 2) {
    if (s.boundary == BoundaryPolicy::kReflect)
      refuse(spell("boundary") + " reflect", "only surface walks reflect");
    if (s.non_manifold.has_value()) refuse(spell("non-manifold"), "it is a surface-walk policy");
    if (s.strategy.has_value()) refuse(spell("strategy"), "it sets the frame of surface walks");
    if (s.mode.has_value() && (k != 1 || *s.mode == FrameMode::kSmooth))
      refuse(
          spell("mode") + " " + std::string(name_of(kModeNames, *s.mode)),
          k == 1 ? "a curve walks in facet or frames mode" : "it sets the frame of surface walks");
  }
  if (k == 1) {
    if (s.nd_choice && (*s.nd_choice < 1 || *s.nd_choice > 3))
      throw ArgumentError(fmt::format("{}: {} is not 1, 2 or 3", spell("nd-choice"), *s.nd_choice));
    if (s.frenet.value_or(false) && s.curve_mode == CurveMode::kTangent2D)
      throw ArgumentError(fmt::format(
          "{} does not go with {} 2d-tangent: 2d-tangent keeps its projection plane fixed, which "
          "the Frenet orientation turns (§2)",
          spell("frenet"), spell("curve-mode")));
  }
}

WalkerOptions Walkable::walker_options(const WalkSettings& s) const {
  check_settings(s);
  WalkerOptions o;
  o.mode = s.mode.value_or(o.mode);
  o.strategy = s.strategy.value_or(o.strategy);
  o.boundary = s.boundary.value_or(o.boundary);
  o.non_manifold = s.non_manifold.value_or(o.non_manifold);
  o.curve_mode = s.curve_mode.value_or(o.curve_mode);
  o.frenet = s.frenet.value_or(o.frenet);
  o.nd_choice = s.nd_choice.value_or(o.nd_choice);
  return o;
}

void Walkable::check_length(double length) const {
  const int k = simplex_dimension();
  if (k == 1 && !std::isfinite(length))
    throw ArgumentError(fmt::format("{} must be finite", spell("length")));
  if (k != 1 && !(std::isfinite(length) && length >= 0))
    throw ArgumentError(
        k == 2 ? fmt::format("{} must be finite and >= 0 on a surface", spell("length"))
               : fmt::format("{} must be finite and >= 0 on a 3-manifold (reverse {} to go back)",
                             spell("length"), spell("direction")));
}

Origin Walkable::origin(const StartRequest& start, const DirectionRequest& dir,
                        bool need_direction) const {
  const int k = simplex_dimension(), n = dimension();
  const std::string st = spell("start"), sp = spell("start-point"), sd = spell("direction"),
                    sa = spell("angle");
  const char* noun = simplex_noun(k);
  Origin o;
  // ---- where
  if (start.simplex && !start.point.empty())
    throw ArgumentError(fmt::format("give either {} or {}, not both", st, sp));
  if (start.simplex) {
    const Index s = *start.simplex;
    if (s < 0 || s >= mesh_.num_simplices())
      throw ArgumentError(
          fmt::format("{}: {} {} out of range (the mesh has {} {}, numbered from 0)", st, noun, s,
                      mesh_.num_simplices(), simplex_plural(k)));
    const Vec b = to_vec(start.barycentric);
    if (!b.allFinite()) throw ArgumentError(fmt::format("{}: barycentrics must be finite", st));
    o.at.simplex = s;
    if (k == 1 && b.size() == 1) {  // SEG:t
      if (!(b[0] >= 0 && b[0] <= 1))
        throw ArgumentError(
            fmt::format("{}: the segment parameter t must be in [0, 1], got {}", st, b[0]));
      o.at.bary = Vec2(1 - b[0], b[0]);
    } else {
      if (b.size() != k + 1)
        throw ArgumentError(
            k == 1
                ? fmt::format("{}: a segment takes its parameter t (or 2 barycentrics), got {} "
                              "numbers",
                              st, b.size())
                : fmt::format("{}: a {} needs {} barycentrics, got {}", st, noun, k + 1, b.size()));
      if ((b.array() < 0).any())
        throw ArgumentError(fmt::format("{}: barycentrics must be >= 0", st));
      if (!(b.sum() > 0))
        throw ArgumentError(fmt::format("{}: barycentrics must not all be 0", st));
      o.at.bary = b / b.sum();
    }
  } else if (!start.point.empty()) {
    if (int(start.point.size()) != n)
      throw ArgumentError(
          fmt::format("{} has {} coordinates, the mesh lives in R^{}", sp, start.point.size(), n));
    const Vec x = to_vec(start.point);
    if (!x.allFinite()) throw ArgumentError(fmt::format("{} must be finite", sp));
    try {
      o.at = locate(mesh_, x);
    } catch (const ArgumentError& e) {
      if (k == 3) throw ArgumentError(fmt::format("{} lies in no tetrahedron of the mesh", sp));
      throw ArgumentError(fmt::format("{}: {}", sp, e.what()));
    }
  } else {
    static const char* kHow[] = {"", "a segment and its parameter t",
                                 "a triangle and 3 barycentrics",
                                 "a tetrahedron and 4 barycentrics"};
    throw ArgumentError(fmt::format("give a start: {} ({}) or {} (x1, ..., xN)", st, kHow[k], sp));
  }
  const Index s = o.at.simplex;
  if (k == 2 && walk_mesh().degenerate(s))
    throw ArgumentError(fmt::format("{}: triangle {} is degenerate (zero area)", st, s));
  if (k == 3 && volume().degenerate(s))
    throw ArgumentError(fmt::format("{}: tetrahedron {} is degenerate (zero volume)", st, s));
  if (k == 1 &&
      !((mesh_.position(mesh_.simplex(s)[1]) - mesh_.position(mesh_.simplex(s)[0])).norm() > 0))
    throw ArgumentError(fmt::format("{}: segment {} has zero length", st, s));

  // ---- which way
  if (dir.angle_deg && k != 2)
    throw ArgumentError(k == 1 ? fmt::format("{} is for surfaces; a curve has one direction", sa)
                               : fmt::format("{} is for surfaces; give {} v1,...,vN", sa, sd));
  if (!dir.direction.empty() && dir.angle_deg)
    throw ArgumentError(fmt::format("give either {} or {}, not both", sd, sa));
  if (!dir.direction.empty()) {
    if (int(dir.direction.size()) != n)
      throw ArgumentError(
          fmt::format("{} has {} components, the mesh lives in R^{}", sd, dir.direction.size(), n));
    const Vec v = to_vec(dir.direction);
    if (!v.allFinite() || v.norm() == 0)
      throw ArgumentError(fmt::format("{} must be a finite nonzero vector", sd));
    if (k == 2) {
      const WalkMesh& wm = walk_mesh();
      const Vec2 d = wm.project(s, v);
      if (d.norm() <= kNoComponent * v.norm())
        throw ArgumentError(fmt::format(
            "{} is perpendicular to start triangle {}: no component in its plane", sd, s));
      // The projected length of a unit vector is the cosine of its angle to the plane; a
      // direction far out of the plane is a mistake, not a heading.
      const double tilt = sw::math::acos(std::clamp(d.norm() / v.norm(), 0.0, 1.0)) * 180 / M_PI;
      if (tilt > kMaxDirectionTiltDeg)
        throw ArgumentError(fmt::format(
            "{} is {:.1f}° out of the plane of start triangle {} (at most {:g}° is accepted): "
            "give a direction along the surface, or {} DEG",
            sd, tilt, s, kMaxDirectionTiltDeg, sa));
      if (tilt > kWarnDirectionTiltDeg)
        o.warnings.push_back(fmt::format(
            "{} is {:.1f}° out of the plane of start triangle {}; walking its projection", sd, tilt,
            s));
      o.layout = d.normalized();
    } else if (k == 3) {
      const Eigen::Map<const Mat> q = volume().basis(s);
      if (!((q.transpose() * v).norm() > kNoComponent * v.norm()))
        throw ArgumentError(fmt::format("{} has no component in start tetrahedron {}", sd, s));
      o.direction = v;
    } else {
      o.direction = v;  // the up of the projection plane (CurveStart::up)
    }
  } else if (dir.angle_deg) {
    if (!std::isfinite(*dir.angle_deg)) throw ArgumentError(fmt::format("{} must be finite", sa));
    o.layout = WalkMesh::direction_at_angle(*dir.angle_deg * M_PI / 180.0);
  } else if (need_direction && k == 2) {
    throw ArgumentError(fmt::format("give a direction: {} (v1, ..., vN) or {} (degrees)", sd, sa));
  } else if (need_direction && k == 3) {
    throw ArgumentError(fmt::format("give a direction: {} (v1, ..., vN)", sd));
  }
  return o;
}

Origin Walkable::default_origin() const {
  const int k = simplex_dimension();
  for (Index s = 0; s < mesh_.num_simplices(); ++s) {
    const bool degenerate =
        k == 2 ? walk_mesh().degenerate(s)
        : k == 3
            ? volume().degenerate(s)
            : !((mesh_.position(mesh_.simplex(s)[1]) - mesh_.position(mesh_.simplex(s)[0])).norm() >
                0);
    if (degenerate) continue;
    Origin o;
    o.at.simplex = s;
    o.at.bary = Barycentric::Constant(k + 1, 1.0 / (k + 1));
    return o;
  }
  throw MeshError(fmt::format("{}: every {} is degenerate", record_->source, simplex_noun(k)));
}

}  // namespace sw::walk
