#pragma once
/// \file parallel.hpp
/// Run one job on several threads, with worker threads kept alive from call to call.
///
/// Why not a fresh std::thread per call: creating and joining a thread costs tens of
/// microseconds each way, a noticeable share of a family of short geodesics
/// (docs/BENCHMARKS.md, "Families"). Kept workers sleep on a condition variable between
/// calls; the caller does not wait for them to wake, it starts as worker 0.
#include <functional>

namespace sw {

/// Call job(id) for id = 0 … threads−1, each on its own thread, and return when all are done.
/// The calling thread runs id 0; the others run on kept worker threads (created the first
/// time they are needed; at most max(8, 4 × hardware threads) are kept). A call that wants
/// more, or finds the kept workers busy (a call from another thread, or a nested call from
/// inside a job), runs on fresh threads, so it never waits for another call and never
/// deadlocks.
/// \param threads  number of ids (clamped to [1, 1024])
/// \param job      called once per id
/// \throw whatever job threw: the exception of the lowest id, after every id has returned
void parallel_run(int threads, const std::function<void(int)>& job);

}  // namespace sw
