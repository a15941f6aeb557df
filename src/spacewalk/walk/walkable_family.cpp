// Families of walks (Figures 8–10) on surfaces and 3-manifolds, held to one crossing budget
// for the whole family (see walkable.hpp).
#include <spacewalk/core/math.hpp>
#include <spacewalk/walk/walkable.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/parallel.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <thread>

namespace sw::walk {
namespace {

/// Thrown by a dry run's batch callback once the family is over its budget.
struct OverBudget {};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// Signed offset of parallel member k of n (k − (n−1)/2)·spacing.
double offset(int k, int n, double spacing) {
  return (k - (n - 1) / 2.0) * spacing;
}

/// Angle of fan member k of n (the same rule as trace_family).
double fan_angle(int k, int n, double spread_deg) {
  const bool full = std::abs(spread_deg) >= 360.0 - 1e-9;
  return full ? 2 * M_PI * k / n
              : (n == 1 ? 0.0 : spread_deg * M_PI / 180.0 * (double(k) / (n - 1) - 0.5));
}

}  // namespace

std::string Walkable::family_what(const FamilyRequest& f) const {
  return fmt::format("this family of {} paths of length {:.6g}", f.count, f.trace.length);
}

void Walkable::check_family(const FamilyRequest& f) const {
  const int k = simplex_dimension();
  if (k == 1)
    throw ArgumentError(fmt::format(
        "family: {} is a curve: a curve has one geodesic through a point, so there is nothing "
        "to fan or set side by side (trace it; families walk surfaces and 3-manifolds)",
        record_->source));
  const bool fan = f.kind == FamilyOptions::Kind::kFan;
  const std::string word = spell(fan ? "fan" : "parallel");
  if (f.count < 1 || f.count > kMaxFamilyCount)
    throw ArgumentError(fmt::format("{} COUNT must be in 1..{}", word, kMaxFamilyCount));
  if (fan && !std::isfinite(f.spread_deg))
    throw ArgumentError(fmt::format("{} must be finite", spell("spread")));
  if (!fan && !(f.spacing > 0 && std::isfinite(f.spacing)))
    throw ArgumentError(fmt::format("{} needs {} D > 0", word, spell("spacing")));
  if (f.threads < 0 || f.threads > 1024)
    throw ArgumentError(fmt::format("{} must be in 0..1024", spell("threads")));
}

void Walkable::check_budget(const FamilyRequest& f) const {
  check_family(f);
  check_settings(f.trace.settings);
  check_length(f.trace.length);
  check_budget_at(f, origin(f.trace.start, f.trace.direction, true));
}

void Walkable::check_budget_at(const FamilyRequest& f, const Origin& o) const {
  const long long budget = f.trace.max_crossings;
  check_budget_value(budget, spell("max-crossings"));
  double length = double(f.count) * std::abs(f.trace.length);
  if (f.kind == FamilyOptions::Kind::kParallel)
    for (int k = 0; k < f.count; ++k) length += std::abs(offset(k, f.count, f.spacing));
  const double estimate = crossing_density() * length;
  if (!(estimate > double(budget))) return;
  if (may_stop_early(f.trace.settings) && dry_run_fits(f, o)) return;
  throw over_budget(estimate, budget, family_what(f), spell("max-crossings"));
}

FamilyOptions Walkable::family_options(const FamilyRequest& f) const {
  FamilyOptions fo;
  fo.kind = f.kind;
  fo.count = f.count;
  fo.spread_deg = f.spread_deg;
  fo.spacing = f.spacing;
  fo.threads = f.threads;
  fo.trace = surface_options(f.trace);  // each member held to the family's budget
  return fo;
}

bool Walkable::dry_run_fits(const FamilyRequest& f, const Origin& o) const {
  FamilyRequest dry = f;
  dry.trace.path = dry.trace.frame = dry.trace.frames = false;
  long long total = 0;
  const FamilyBatch sum = [&](int, std::span<const TraceResult> members) {
    for (const TraceResult& m : members) total += m.crossings;
    if (total >= f.trace.max_crossings) throw OverBudget{};
  };
  try {
    if (simplex_dimension() == 2)
      trace_family_each(walk_mesh(), surface_point(o.at), o.layout, family_options(dry), nullptr,
                        nullptr, sum);
    else
      volume_family(dry, o, &sum, 256);
  } catch (const OverBudget&) {
    return false;
  }
  return true;
}

FamilyResult Walkable::family(const FamilyRequest& f, std::vector<std::string>* warnings) const {
  return run_family(f, nullptr, 0, warnings);
}

FamilyResult Walkable::family_each(const FamilyRequest& f, const FamilyBatch& each, int batch,
                                   std::vector<std::string>* warnings) const {
  return run_family(f, &each, batch, warnings);
}

Origin Walkable::checked_family_origin(const FamilyRequest& f,
                                       std::vector<std::string>* warnings) const {
  check_family(f);
  check_settings(f.trace.settings);
  check_length(f.trace.length);
  Origin o = origin(f.trace.start, f.trace.direction, true);
  if (warnings) warnings->insert(warnings->end(), o.warnings.begin(), o.warnings.end());
  check_budget_at(f, o);
  return o;
}

namespace {

/// The whole family held to its budget: every member stops at it, and the running total is
/// checked after every batch (a streamed family fails before its next batch is traced).
class FamilyBudget {
 public:
  FamilyBudget(const FamilyRequest& f, std::string what, std::string flag)
      : f_(f), what_(std::move(what)), flag_(std::move(flag)) {}
  /// \throw BudgetError once the family is over its budget
  void add(long long crossings, double length, StopReason stopped) {
    total_ += crossings;
    walked_ += std::abs(length);
    if (stopped == StopReason::kMaxCrossings || total_ >= f_.trace.max_crossings)
      throw budget_reached(total_, walked_, double(f_.count) * f_.trace.length,
                           f_.trace.max_crossings, what_, flag_);
  }
  void add(std::span<const TraceResult> members) {
    for (const TraceResult& m : members) add(m.crossings, m.length, m.stopped);
  }
  void add(const WalkPaths& members) {
    for (size_t k = 0; k < members.size(); ++k)
      add(members.crossings[k], members.lengths[k], members.stopped[k]);
  }

 private:
  const FamilyRequest& f_;
  std::string what_, flag_;
  long long total_ = 0;
  double walked_ = 0;
};

/// Append a member's path (points, faces, the simplex it ends in) and totals to `out`.
void append_member(WalkPaths& out, const WalkResult& m) {
  if (out.arrays.dimension == 0) out.arrays.dimension = m.dimension;
  out.arrays.append(m.path.points.data(), m.path.size(), m.path.simplices.data(),
                    m.path.simplices.size(), m.end.simplex);
  out.lengths.push_back(m.length);
  out.crossings.push_back(m.crossings);
  out.stopped.push_back(m.stopped);
}

}  // namespace

FamilyResult Walkable::run_family(const FamilyRequest& f, const FamilyBatch* each, int batch,
                                  std::vector<std::string>* warnings) const {
  const Origin o = checked_family_origin(f, warnings);
  FamilyBudget budget(f, family_what(f), spell("max-crossings"));
  const auto add = [&](std::span<const TraceResult> members) { budget.add(members); };
  const FamilyBatch checked = [&](int first, std::span<const TraceResult> members) {
    add(members);
    (*each)(first, members);
  };
  FamilyResult fr;
  if (simplex_dimension() == 2) {
    const WalkMesh& wm = walk_mesh();
    const FamilyOptions fo = family_options(f);
    const TangentField* tf = fo.trace.mode != FrameMode::kFacet ? &tangents() : nullptr;
    const VertexFrames* vf = fo.trace.mode == FrameMode::kFrames ? &vertex_frames() : nullptr;
    if (each) {
      fr = trace_family_each(wm, surface_point(o.at), o.layout, fo, tf, vf, checked, batch);
    } else {
      fr = trace_family(wm, surface_point(o.at), o.layout, fo, tf, vf);
      add(fr.paths);
    }
  } else {
    fr = volume_family(f, o, each ? &checked : nullptr, batch);
    if (!each) add(fr.paths);
  }
  fr.mesh = record_;
  return fr;
}

FamilyResult Walkable::family_paths(const FamilyRequest& f, WalkPaths& out,
                                    std::vector<std::string>* warnings) const {
  return run_family_paths(f, &out, nullptr, 0, warnings);
}

FamilyResult Walkable::family_paths_each(const FamilyRequest& f, const FamilyPathsBatch& each,
                                         int batch, std::vector<std::string>* warnings) const {
  return run_family_paths(f, nullptr, &each, batch, warnings);
}

FamilyResult Walkable::run_family_paths(const FamilyRequest& f, WalkPaths* out,
                                        const FamilyPathsBatch* each, int batch,
                                        std::vector<std::string>* warnings) const {
  FamilyRequest g = f;  // the paths alone
  g.trace.path = true;
  g.trace.frame = g.trace.frames = false;
  const Origin o = checked_family_origin(g, warnings);
  FamilyBudget budget(g, family_what(g), spell("max-crossings"));
  if (out) out->clear();
  FamilyResult fr;
  if (simplex_dimension() == 2) {
    const FamilyOptions fo = family_options(g);
    if (each) {
      fr = trace_family_paths_each(
          walk_mesh(), surface_point(o.at), o.layout, fo,
          [&](int first, const WalkPaths& members) {
            budget.add(members);
            (*each)(first, members);
          },
          batch);
    } else {
      fr = trace_family_paths(walk_mesh(), surface_point(o.at), o.layout, fo, *out);
      budget.add(*out);
    }
  } else {
    WalkPaths scratch;
    const FamilyBatch copy = [&](int first, std::span<const WalkResult> members) {
      WalkPaths& to = each ? scratch : *out;
      if (each) to.clear();
      for (const WalkResult& m : members) append_member(to, m);
      budget.add(members);
      if (each) (*each)(first, to);
    };
    fr = volume_family(g, o, &copy, each ? batch : 256);
    if (out && out->arrays.dimension == 0) out->arrays.dimension = dimension();
  }
  fr.mesh = record_;
  return fr;
}

FamilyResult Walkable::volume_family(const FamilyRequest& f, const Origin& o,
                                     const FamilyBatch* each, int batch) const {
  const VolumeWalker& vw = volume();
  VolumeStart s0;
  s0.tet = o.at.simplex;
  s0.barycentric = Vec4(o.at.bary[0], o.at.bary[1], o.at.bary[2], o.at.bary[3]);
  s0.direction = o.direction;
  // The start frame: row x the direction, row y its completion in the tetrahedron's 3-space;
  // the fan turns x towards y, parallel members start along ±y.
  const VolumeState start = vw.start(s0);
  const Vec x = start.frame.rotation.row(0).transpose(),
            y = start.frame.rotation.row(1).transpose();
  const int n = f.count;
  struct Seed {
    VolumeStart at;
    bool ok = true;
  };
  const auto seed = [&](int k) {
    Seed sd;
    if (f.kind == FamilyOptions::Kind::kFan) {
      const double a = fan_angle(k, n, f.spread_deg);
      sd.at = s0;
      sd.at.direction = sw::math::cos(a) * x + sw::math::sin(a) * y;
      return sd;
    }
    // Walk the offset along ±y; the frame's rows follow the walk (hinge rotations), so its
    // row x is then the start direction transported parallel along the offset.
    const double off = offset(k, n, f.spacing);
    VolumeState st = start;
    st.direction = off >= 0 ? y : Vec(-y);
    VolumeWalkOptions vo;
    vo.record_path = false;
    vo.cancel = f.trace.cancel;
    const VolumeWalkResult r = vw.advance(st, std::abs(off), vo);
    sd.at.tet = st.tet;
    sd.at.barycentric = st.bary;
    sd.at.direction = st.frame.rotation.row(0).transpose();
    sd.ok = r.stopped == StopReason::kLength;
    return sd;
  };
  VolumeWalkOptions vo;
  vo.record_path = f.trace.path;
  vo.record_frames = f.trace.frames;
  vo.max_crossings = f.trace.max_crossings;
  vo.cancel = f.trace.cancel;
  int threads = f.threads > 0 ? f.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::clamp(threads, 1, n);
  const int b = each ? std::clamp(batch, 1, n) : n;
  std::vector<WalkResult> slots(static_cast<size_t>(b));
  FamilyResult fr;
  fr.threads = threads;
  std::vector<double> cpu(static_cast<size_t>(threads), 0.0);
  for (int b0 = 0; b0 < n; b0 += b) {
    const int b1 = std::min(n, b0 + b);
    std::atomic<int> next{b0};
    const auto t0 = std::chrono::steady_clock::now();
    parallel_run(std::min(threads, b1 - b0), [&](int id) {
      const double c0 = thread_cpu_seconds();
      for (int k; (k = next.fetch_add(1, std::memory_order_relaxed)) < b1;) {
        const Seed sd = seed(k);
        WalkResult& out = slots[size_t(k - b0)];
        if (sd.ok) {
          out = vw.walk(sd.at, f.trace.length, vo);
        } else {  // the offset walk left the manifold: an empty member that says so
          out = vw.walk(sd.at, 0.0, vo);
          out.requested_length = f.trace.length;
          out.stopped = StopReason::kBoundary;
        }
      }
      cpu[size_t(id)] += thread_cpu_seconds() - c0;
    });
    fr.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (int k = b0; k < b1; ++k) fr.crossings += slots[size_t(k - b0)].crossings;
    if (each) (*each)(b0, std::span<const WalkResult>(slots.data(), size_t(b1 - b0)));
  }
  for (double c : cpu) fr.cpu_seconds += c;
  if (!each) fr.paths = std::move(slots);
  return fr;
}

}  // namespace sw::walk
