// core/: the flat point list the walkers return their paths in (PointArray), and the kept
// worker threads families run on (parallel_run).
#include <spacewalk/core/parallel.hpp>
#include <spacewalk/core/point_array.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <thread>

using sw::ArgumentError;
using sw::PointArray;
using sw::Vec;

TEST(PointArray, StoresPointsContiguouslyInOrder) {
  PointArray a(3);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.size(), 0u);
  for (int k = 0; k < 100; ++k) a.push_back(Vec::LinSpaced(3, 3 * k, 3 * k + 2));
  ASSERT_EQ(a.size(), 100u);
  EXPECT_EQ(a.dimension(), 3);
  // Point k is coordinates 3k, 3k+1, 3k+2 of one block.
  for (size_t i = 0; i < 300; ++i) EXPECT_EQ(a.data()[i], double(i));
  EXPECT_EQ(a[57], Vec::LinSpaced(3, 171, 173));
  EXPECT_EQ(a.front(), Vec::LinSpaced(3, 0, 2));
  EXPECT_EQ(a.back(), Vec::LinSpaced(3, 297, 299));
}

TEST(PointArray, IteratesLikeTheVectorsItReplaces) {
  PointArray a;
  EXPECT_EQ(a.dimension(), 0);
  std::vector<Vec> ref;
  for (int k = 0; k < 7; ++k) ref.push_back(Vec::Constant(5, 0.5 * k));
  for (const Vec& v : ref) a.push_back(v);
  EXPECT_EQ(a.dimension(), 5);  // fixed by the first point
  size_t k = 0;
  for (const auto& p : a) EXPECT_EQ(p, ref[k++]);
  EXPECT_EQ(k, ref.size());
  EXPECT_EQ(a.end() - a.begin(), 7);
  EXPECT_EQ(a.to_vectors(), ref);
  a[3](4) = -1;  // writable view into the block
  EXPECT_EQ(a.data()[3 * 5 + 4], -1);
}

TEST(PointArray, EmplaceBackAppendsAZeroPointToFillIn) {
  PointArray a(4);
  a.push_back(Vec::Ones(4));
  auto x = a.emplace_back();
  EXPECT_EQ(Vec(x), Vec::Zero(4));
  x += 2 * Vec::Ones(4);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1], Vec::Constant(4, 2));
  EXPECT_EQ(a[0], Vec::Ones(4));
  double* more = a.grow(3);  // three zero points to fill in, after the two
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(more, a.data() + 8);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(more[i], 0.0);
  more[11] = 7;
  EXPECT_EQ(a.back()(3), 7);
  EXPECT_EQ(a[1], Vec::Constant(4, 2));  // earlier points kept
}

TEST(PointArray, RefusesAPointOfAnotherDimension) {
  PointArray a(3);
  a.push_back(Vec::Zero(3));
  EXPECT_THROW(a.push_back(Vec::Zero(4)), ArgumentError);
  EXPECT_THROW(a.push_back(Vec::Zero(2)), ArgumentError);
  EXPECT_EQ(a.size(), 1u);  // nothing half-appended
  a.clear();
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.dimension(), 3);
}

// Every id runs exactly once, each on its own thread, id 0 on the caller; over many calls
// with growing and shrinking thread counts (kept workers are reused and skipped correctly).
TEST(ParallelRun, EachIdRunsOnceOnItsOwnThreadCallerIsIdZero) {
  const std::thread::id caller = std::this_thread::get_id();
  for (int call = 0; call < 300; ++call) {
    const int threads = 1 + (call * 7) % 9;  // 1 … 9, not monotone
    std::vector<std::atomic<int>> runs(static_cast<size_t>(threads));
    std::vector<std::thread::id> who(static_cast<size_t>(threads));
    sw::parallel_run(threads, [&](int id) {
      ASSERT_GE(id, 0);
      ASSERT_LT(id, threads);
      runs[size_t(id)].fetch_add(1);
      who[size_t(id)] = std::this_thread::get_id();
    });
    std::set<std::thread::id> distinct(who.begin(), who.end());
    ASSERT_EQ(distinct.size(), size_t(threads)) << "call " << call;
    ASSERT_EQ(who[0], caller) << "call " << call;
    for (int id = 0; id < threads; ++id)
      ASSERT_EQ(runs[size_t(id)].load(), 1) << "call " << call << " id " << id;
  }
}

// The ids really run at the same time: each waits until all have arrived (a barrier), which
// would hang if the pool ran them one after another.
TEST(ParallelRun, IdsRunConcurrently) {
  for (int threads : {2, 4, 8}) {
    std::atomic<int> arrived{0};
    sw::parallel_run(threads, [&](int) {
      arrived.fetch_add(1);
      while (arrived.load() < threads) std::this_thread::yield();
    });
    EXPECT_EQ(arrived.load(), threads);
  }
}

TEST(ParallelRun, RethrowsTheLowestIdsExceptionAfterAllIdsReturn) {
  std::atomic<int> done{0};
  try {
    sw::parallel_run(4, [&](int id) {
      done.fetch_add(1);
      if (id == 3) throw std::runtime_error("three");
      if (id == 1) throw std::runtime_error("one");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "one");
  }
  EXPECT_EQ(done.load(), 4);
  // The pool is usable afterwards.
  std::atomic<int> again{0};
  sw::parallel_run(3, [&](int) { again.fetch_add(1); });
  EXPECT_EQ(again.load(), 3);
}

// A job that itself calls parallel_run, and two callers at once: neither waits for the
// other (the busy pool falls back to fresh threads), so neither deadlocks.
TEST(ParallelRun, NestedAndConcurrentCallsComplete) {
  std::atomic<int> inner{0};
  sw::parallel_run(3, [&](int) { sw::parallel_run(2, [&](int) { inner.fetch_add(1); }); });
  EXPECT_EQ(inner.load(), 6);

  std::atomic<int> total{0};
  auto caller = [&] {
    for (int i = 0; i < 200; ++i) sw::parallel_run(2, [&](int) { total.fetch_add(1); });
  };
  std::thread a(caller), b(caller);
  a.join();
  b.join();
  EXPECT_EQ(total.load(), 800);
}

// More threads than the pool keeps: fresh threads, the same contract.
TEST(ParallelRun, ManyThreadsRunOnFreshThreads) {
  const int threads = 200;
  std::vector<std::thread::id> who(static_cast<size_t>(threads));
  sw::parallel_run(threads, [&](int id) { who[size_t(id)] = std::this_thread::get_id(); });
  EXPECT_EQ(std::set<std::thread::id>(who.begin(), who.end()).size(), size_t(threads));
  EXPECT_EQ(who[0], std::this_thread::get_id());
}

TEST(ParallelRun, ClampsTheThreadCount) {
  std::atomic<int> runs{0};
  sw::parallel_run(0, [&](int id) {
    EXPECT_EQ(id, 0);
    runs.fetch_add(1);
  });
  sw::parallel_run(-5, [&](int) { runs.fetch_add(1); });
  EXPECT_EQ(runs.load(), 2);
}
