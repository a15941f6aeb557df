#pragma once
/// \file cancel.hpp
/// Stopping a long walk from outside: Ctrl-C in Python (the module polls the interpreter's
/// signals through `poll`), SIGINT in the command line (a signal handler calls request()).
/// The walkers look at it every kCancelEvery crossings (trace, family, every K; Walker
/// steps), so a cancelled walk ends within microseconds and throws Cancelled.
#include <spacewalk/core/error.hpp>

#include <atomic>
#include <functional>
#include <thread>

namespace sw::walk {

/// Crossings between two looks at a Cancel (a look is one atomic load; the poll, where one
/// is set, runs on its own thread only).
inline constexpr long long kCancelEvery = 16384;

/// A walk stopped by its Cancel.
class Cancelled : public Error {
 public:
  /// what() is "interrupted".
  Cancelled() : Error("interrupted") {}
};

/// A stop request for walks, safe to set from any thread or a signal handler.
class Cancel {
 public:
  /// \param poll  called (on the thread that made this Cancel only) at each look; returning
  ///              true cancels. Python: PyErr_CheckSignals under the GIL.
  explicit Cancel(std::function<bool()> poll = {})
      : poll_(std::move(poll)), poll_thread_(std::this_thread::get_id()) {}
  /// Not copyable: every walk given it must look at the one flag.
  Cancel(const Cancel&) = delete;
  /// Not assignable, as it is not copyable.
  Cancel& operator=(const Cancel&) = delete;

  /// Ask every walk that looks at this to stop (any thread; async-signal-safe).
  void request() noexcept { requested_.store(true, std::memory_order_relaxed); }
  /// \return whether a stop was asked for
  bool requested() const noexcept { return requested_.load(std::memory_order_relaxed); }

  /// One look: polls (on the poll's thread) and throws when cancelled.
  /// \throw Cancelled
  void check() const {
    if (!requested() && poll_ && std::this_thread::get_id() == poll_thread_ && poll_())
      requested_.store(true, std::memory_order_relaxed);
    if (requested()) throw Cancelled();
  }

 private:
  std::function<bool()> poll_;
  std::thread::id poll_thread_;
  mutable std::atomic<bool> requested_{false};
  static_assert(std::atomic<bool>::is_always_lock_free, "request() must be async-signal-safe");
};

}  // namespace sw::walk
