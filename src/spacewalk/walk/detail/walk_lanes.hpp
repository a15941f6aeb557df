#pragma once
/// \file detail/walk_lanes.hpp
/// Internals of the surface walk engine (surface.cpp) shared with the bulk walker (bulk.cpp):
/// the fast crossing kernel and the resumable general loop. Not public API.
#include <spacewalk/core/tolerances.hpp>
#include <spacewalk/walk/surface.hpp>

#include <cstdint>

// No SLP vectorisation in the engine (surface.cpp, bulk.cpp: every file that includes this;
// g++ only; results unchanged, it only packs scalar ops): it packed the walk's direction
// {dx, dy} with an unaligned load across the two 16-byte stores of the previous crossing,
// which the CPU cannot forward (a store-forwarding stall on every crossing).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif

namespace sw::walk::detail {

constexpr int kNext3[3] = {1, 2, 0}, kPrev3[3] = {2, 0, 1};
constexpr double kSign[2] = {-1.0, 1.0};

/// Prefetch record g (both ends: a 40-byte record can straddle two cache lines). g = −1 (no
/// plain neighbour) prefetches the 40 bytes before the array: harmless (a prefetch never
/// faults), and cheaper than clamping g. Integer arithmetic: no out-of-range pointer.
inline void prefetch_record(const WalkMesh::Record* recs, Index g) {
  const std::intptr_t offset = std::intptr_t(g) * std::intptr_t(sizeof(WalkMesh::Record));
  const std::uintptr_t p = reinterpret_cast<std::uintptr_t>(recs) + std::uintptr_t(offset);
  __builtin_prefetch(reinterpret_cast<const void*>(p));
  __builtin_prefetch(reinterpret_cast<const void*>(p + sizeof(WalkMesh::Record) - 1));
}

/// Two doubles as one value (GCC/Clang vector extension; SSE2 on x86-64, plain scalar code
/// elsewhere): the direction and the transported reference go through the same edge map, so
/// their x components travel together and their y components together. Element-wise
/// IEEE arithmetic: each lane of the pair computes exactly what the scalar code would.
typedef double Pair __attribute__((vector_size(16)));

/// What a recording lane keeps besides the walk (nothing for NoLog: the lanes of walk() and
/// walk_many() keep their layout).
template <class Log, bool = Log::kRecords>
struct LaneLog {};
template <class Log>
struct LaneLog<Log, true> {
  Log* log = nullptr;        // told each crossing
  Index face = 0, left = 0;  // r's index and the face the last crossing left
};

/// The common crossing, without an observer or with one that wants only reached() (
/// it is told each crossing point): manifold interior edge, non-degenerate neighbour, no
/// vertex within tol::kVertexHit, not the last segment. A lane is entered with
/// a state that has just come in through local edge `entry` (its barycentric is 0; the other
/// two are >= tol::kVertexHit) and makes crossings until one is not of that kind; then it
/// leaves the state at the start of that segment, untouched, for the general code. The
/// decisions are the general code's (same exit edge, same vertex test), the arithmetic
/// differs in the last bits only. Per crossing:
///  - barycentric derivative scaled by l·y2 (no division): db_2 = d_y l, db_1 = d_x y2 − d_y x2;
///  - exit edge among the two other edges by one cross-multiplied comparison, one division;
///  - direction (and reference) mapped through the shared edge with unnormalised edge
///    vectors of both layouts and one division by |F|², kept at unit length by a Newton
///    factor (1.5 − |d|²/2) instead of a sqrt;
///  - barycentrics renormalised by the first-order factor 2 − (b_j + b_k) (their sum is 1 up
///    to round-off); the neighbour's local vertex order from Record::across.
/// A crossing is done in two halves: `leave` decides the exit and the next face and requests
/// its record (prefetch), `enter` reads that record and finishes the edge map. walk() runs
/// them back to back; walk_many() runs `enter` one round later, so the record's cache miss
/// overlaps the other lanes' work. The lane keeps only the two barycentrics that are not
/// the entry edge's (that one is 0), in an order relative to the entry edge, and makes every
/// choice between the two candidate exit edges an index, not a branch: the choice is a coin
/// toss for the branch predictor, which a branch would mispredict about every other
/// crossing.
///
/// `Log` records the crossings without an observer call: NoLog (nothing, or `obs` when set),
/// or a path recorder of the bulk walker (bulk.cpp). A recorder is told each crossing in
/// `enter`, off the chain of dependent loads: `prefetch(g)` when `leave` has chosen the next
/// face g, then `crossing(f, g, e, b1, b0)` (left face f, entered face g through its local
/// edge e, the barycentrics b1 of g's local (e+1)%3 and b0 of (e+2)%3: the point walk() tells
/// an observer, in the new face's terms).
template <class Log>
struct FastLaneT : LaneLog<Log> {
  const WalkMesh::Record* recs = nullptr;
  const WalkMesh::Record* r = nullptr;  // current face
  int e = 0;                            // entry edge of r: its barycentric is exactly 0
  // Barycentrics of local vertices (e+2)%3 and (e+1)%3 (index 1 = the one after e): every
  // choice below between the two is an index, not a branch (random, so unpredictable).
  double bw[2] = {0, 0};
  Pair vx = {1, 1}, vy = {0, 0};  // {direction, reference}: x components, y components
  double rem = 0, walked = 0;
  long long n = 0, limit = 0;
  // What `leave` leaves for `enter`: the components along and across the shared edge and the
  // scale (per vector of the pair). Everything else `leave` has already moved to the new face.
  Pair va = {0, 0}, vn = {0, 0}, vk = {0, 0};
  WalkObserver* obs = nullptr;  // told reached() at each crossing (wants_crossings() false)

  /// \pre st.at.bary[entry] == 0 (the walk has just crossed edge `entry`)
  void load(const WalkMesh::Record* records, const WalkState& st, int entry, double remaining,
            const WalkStats& stats, long long crossing_limit) {
    recs = records;
    r = recs + st.at.face;
    if constexpr (Log::kRecords) this->face = st.at.face;
    e = entry;
    bw[1] = st.at.bary[kNext3[e]];
    bw[0] = st.at.bary[kPrev3[e]];
    vx = Pair{st.direction.x(), st.reference.x()};
    vy = Pair{st.direction.y(), st.reference.y()};
    rem = remaining;
    walked = stats.walked;
    n = stats.crossings;
    limit = crossing_limit;
  }
  /// \pre no crossing pending (leave() false, or enter() done)
  void store(WalkState& st, double& remaining, WalkStats& stats) const {
    st.at.face = Index(r - recs);
    st.at.bary[e] = 0;
    st.at.bary[kNext3[e]] = bw[1];
    st.at.bary[kPrev3[e]] = bw[0];
    st.direction = Vec2(vx[0], vy[0]);
    st.reference = Vec2(vx[1], vy[1]);
    remaining = rem;
    stats.walked = walked;
    stats.crossings = n;
  }
  /// Decide the crossing out of r and move to the next face (position, barycentrics); false
  /// (nothing changed) if it is not a plain one.
  bool leave() {
    const int a = kNext3[e], c = kPrev3[e];
    // The next face is one of these two: start loading both while this one computes (both
    // ends of each record: a 40-byte record can straddle two cache lines).
    prefetch_record(recs, r->next[a]);
    prefetch_record(recs, r->next[c]);
    const double l = r->l, x2 = r->x2, y2 = r->y2;
    const double dx = vx[0], dy = vy[0];
    double db[3];
    db[2] = dy * l;
    db[1] = dx * y2 - dy * x2;
    db[0] = -(db[1] + db[2]);
    const double dbe = db[e];
    if (dbe < 0) return false;  // heading back out through the entry edge (grazing)
    // Exit edge: the smaller of b_a/(−db_a), b_c/(−db_c) over those with db < 0 (b_a, b_c > 0;
    // at least one db is < 0 since they sum to 0 and db_e >= 0).
    const int xa = bw[1] * -db[c] < bw[0] * -db[a];
    const int x = c ^ ((a ^ c) & -xa), o = a ^ c ^ x;  // xa ? a : c, without a branch
    const double tp = bw[xa] / -db[x];
    const double t = tp * (l * y2);            // arc length (|d| = 1)
    if (!(t > 0) || !(t < rem)) return false;  // last segment, zero length, or not finite
    // The new barycentrics of the exit edge's ends: o, the entry-side candidate not taken, and
    // e (b_e = 0; `0 +` keeps the general code's arithmetic exactly, signed zeros included).
    const double nbo = bw[xa ^ 1] + tp * db[o], nbe = 0.0 + tp * dbe;
    // A vertex: the straightest rule (general code).
    if (!(nbo >= tol::kVertexHit && nbe >= tol::kVertexHit)) return false;
    const Index g = r->next[x];
    if (g < 0 || n + 1 >= limit) return false;
    const double corr = 2 - (nbo + nbe);
    const double po = nbo * corr, pe = nbe * corr;
    if constexpr (Log::kRecords) {
      this->log->prefetch(g);
      this->left = this->face;
      this->face = g;
    } else if (obs) {  // the crossing point, in face r (as the general code reports it)
      SurfacePoint p{Index(r - recs), Vec3::Zero()};
      p.bary[o] = po;
      p.bary[e] = pe;
      obs->reached(p);
    }
    const std::uint8_t tr = r->across[x];
    const int same = (tr >> 2) & 1;
    const double sg = kSign[same];
    // F: edge x of r run from local j = x+1 to k = x+2 (counter-clockwise). The map keeps the
    // components along the edge and across it (EdgeMap): d' = (d·F) E_g + (d·N_f) N_g over
    // |F|², with N_f = F turned clockwise (outward), N_g = G turned counter-clockwise (inward),
    // G the neighbour's edge run counter-clockwise, E_g = sg·G the same edge direction as F.
    const double fx[3] = {x2 - l, -x2, l}, fy[3] = {y2, -y2, 0};
    const double Fx = fx[x], Fy = fy[x];
    const double inv = 1.0 / (Fx * Fx + Fy * Fy);
    vk = inv * (1.5 - 0.5 * (vx * vx + vy * vy));
    va = (vx * Fx + vy * Fy) * sg;
    vn = vx * Fy - vy * Fx;
    rem -= t;
    walked += t;
    ++n;
    // Into the neighbour: its entry edge gj = tr & 3; j (o if x = a, else e) lands on
    // (gj+1)%3 when the layouts run the edge the same way round, else on (gj+2)%3.
    const int flip = xa ^ same;
    bw[flip] = pe;
    bw[flip ^ 1] = po;
    e = tr & 3;
    r = recs + g;
    return true;
  }
  /// Finish the pending crossing: the direction and reference in the new face's layout (its
  /// record was prefetched by `leave`).
  void enter() {
    const double gx[3] = {r->x2 - r->l, -r->x2, r->l}, gy[3] = {r->y2, -r->y2, 0};
    const double Gx = gx[e], Gy = gy[e];
    vx = (va * Gx - vn * Gy) * vk;
    vy = (va * Gy + vn * Gx) * vk;
    if constexpr (Log::kRecords) this->log->crossing(this->left, this->face, e, bw[1], bw[0]);
  }
};

/// The lanes of walk() and walk_many(): no recorder.
struct NoLog {
  static constexpr bool kRecords = false;
};
using FastLane = FastLaneT<NoLog>;

/// One walk as a resumable loop: start() validates and settles the start,
/// segment() is one pass of the general loop (one segment: a crossing, a vertex, a
/// reflection or the end). walk() alternates fast_run and segment(); walk_many() interleaves
/// several of these. With an observer that wants crossed() (kFast = false: view frames) this
/// is the walk loop as it was.
template <bool kFast>
struct WalkRun {
  const WalkMesh& wm;
  WalkState& st;
  const WalkOptions& opt;
  WalkObserver* obs;
  WalkStats& stats;
  double remaining = 0;
  int zero_run = 0;
  long long crossing_limit = 0;
  int entry = -1;  // local edge of st.at.face the walk just came in through (fast path)

  /// \return false when the walk is already over
  bool start(double length);
  /// One segment of the general code. \return false when the walk is over
  bool segment();
};

extern template struct WalkRun<true>;
extern template struct WalkRun<false>;

}  // namespace sw::walk::detail
