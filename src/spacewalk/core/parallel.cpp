#include <spacewalk/core/parallel.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <unistd.h>

namespace sw {

namespace {

constexpr int kMaxThreads = 1024;

void run_on_fresh_threads(int threads, const std::function<void(int)>& job) {
  std::vector<std::thread> extra;
  extra.reserve(size_t(threads - 1));
  for (int id = 1; id < threads; ++id) extra.emplace_back(job, id);
  job(0);
  for (auto& t : extra) t.join();
}

/// Workers 1 … size() kept asleep between calls. One call at a time (busy_); a call that finds
/// the pool busy runs on fresh threads instead.
class Pool {
 public:
  ~Pool() {
    {
      std::lock_guard<std::mutex> lk(m_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
  }

  /// false: the pool is in use, the call wants more threads than are kept, or this is a
  /// forked child (whose workers do not exist).
  bool try_run(int threads, const std::function<void(int)>& job) {
    if (threads - 1 > kept_limit_ || getpid() != pid_) return false;
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy) return false;
    {
      std::lock_guard<std::mutex> lk(m_);
      while (int(workers_.size()) < threads - 1) {
        const int id = int(workers_.size()) + 1;
        workers_.emplace_back([this, id] { loop(id); });
      }
      job_ = &job;
      active_ = threads - 1;
      pending_.store(threads - 1, std::memory_order_relaxed);
      ++generation_;
    }
    wake_.notify_all();
    job(0);
    // The others finish about when the caller does (the jobs share their work out), so spin
    // a little before sleeping: waking a sleeping vCPU costs tens of µs here.
    const auto t0 = std::chrono::steady_clock::now();
    while (pending_.load(std::memory_order_acquire) != 0) {
      if (std::chrono::steady_clock::now() - t0 > std::chrono::microseconds(200)) {
        std::unique_lock<std::mutex> lk(m_);
        done_.wait(lk, [&] { return pending_.load(std::memory_order_acquire) == 0; });
        break;
      }
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    return true;
  }

 private:
  void loop(int id) {
    std::uint64_t seen =
        0;  // the pool's generation starts above 0: a new worker runs the call it was made for
    for (;;) {
      const std::function<void(int)>* job = nullptr;
      {
        std::unique_lock<std::mutex> lk(m_);
        wake_.wait(lk, [&] { return stop_ || (generation_ != seen && id <= active_); });
        if (stop_) return;
        seen = generation_;
        job = job_;
      }
      (*job)(id);
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lk(m_);
        done_.notify_one();
      }
    }
  }

  const pid_t pid_ = getpid();
  // At most this many workers stay asleep for the life of the process (a library caller who
  // asked once for 1000 threads should not keep 999); bigger calls get fresh threads.
  const int kept_limit_ = std::max(8, 4 * int(std::thread::hardware_concurrency()));
  std::mutex busy_;  // held for a whole call
  std::mutex m_;     // guards the fields below but pending_
  std::condition_variable wake_, done_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  int active_ = 0;  // ids 1 … active_ take part in the current call
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  std::atomic<int> pending_{0};
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

void parallel_run(int threads, const std::function<void(int)>& job) {
  threads = std::clamp(threads, 1, kMaxThreads);
  // Exceptions are carried to the caller: the first by id is rethrown once all ids are done.
  std::vector<std::exception_ptr> errors(static_cast<size_t>(threads));
  const std::function<void(int)> guarded = [&](int id) {
    try {
      job(id);
    } catch (...) {
      errors[size_t(id)] = std::current_exception();
    }
  };
  if (threads == 1)
    guarded(0);
  else if (!pool().try_run(threads, guarded))
    run_on_fresh_threads(threads, guarded);
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace sw
