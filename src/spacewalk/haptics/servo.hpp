#pragma once
/// \file servo.hpp
/// The haptic servo loop: its own thread, paced by the wall clock (absolute
/// clock_nanosleep deadlines on CLOCK_MONOTONIC, 1 kHz by default, the usual haptic rate),
/// each tick reading the device, running the force model (walk + proxy + force) and sending
/// the force back. The newest state goes to the render thread through a triple buffer (no
/// locks on the hot path); statistics say how well the wall clock was kept.
#include <spacewalk/haptics/device.hpp>
#include <spacewalk/haptics/force.hpp>
#include <spacewalk/haptics/triple_buffer.hpp>

#include <array>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace sw::haptics {

/// Largest rate the loop accepts (Hz): beyond it a tick is shorter than a context switch.
inline constexpr double kMaxRate = 20000;
/// Largest number of recorded ticks (memory guard: 10 M ticks is ~3 h at 1 kHz).
inline constexpr long long kMaxRecordedTicks = 10'000'000;
/// Ticks kept for the live percentiles of the tick's work.
inline constexpr int kWorkWindow = 4096;
/// Ticks between two updates of the live figures (rate, p99) in the snapshot.
inline constexpr int kLiveEvery = 500;
/// Ambient dimensions up to this go into the snapshot's frame (the viewer draws with it).
inline constexpr int kSnapshotDim = 8;

/// How the servo loop runs: rate, duration, recording, scheduling and the device's axes.
struct LoopOptions {
  double rate_hz = 1000;  ///< ticks per second, in (0, kMaxRate]
  double seconds = 0;     ///< > 0: stop after this much loop time; 0: run until stop()
  bool record = false;    ///< keep every tick (needs seconds > 0)
  /// Ask for SCHED_FIFO (priority kRealtimePriority) for the loop thread, as haptic servo
  /// loops do: a 1 kHz loop among busy processes otherwise waits for the scheduler. Falls back
  /// to normal scheduling silently when not permitted (LoopStats::realtime says which).
  bool realtime = true;
  /// Device coordinates → view coordinates (a rotation: e.g. treadmill orientation, where the
  /// device's "down" is the gaze z). The probe is mapped by it, the force by its transpose.
  Mat3 device_to_view = Mat3::Identity();
};

/// SCHED_FIFO priority of the loop thread (low among real-time priorities: above every
/// normal process, below the kernel's own threaded interrupts at 50).
inline constexpr int kRealtimePriority = 10;

/// \throw ArgumentError naming the bad option (device_to_view not a rotation included)
/// \param o  the options
void validate(const LoopOptions& o);

/// One tick as recorded (view coordinates of that tick's frame).
struct TickRecord {
  double t = 0;  ///< loop time (tick index / rate)
  /// \var probe
  /// the probe position
  /// \var proxy
  /// the god-object proxy
  Vec3 probe, proxy, force;     ///< the force rendered
  bool touching = false;        ///< the constraint was active
  walk::SurfacePoint at;        ///< the proxy's surface point (K = 2)
  walk::SurfacePoint p;         ///< the walker's P (K = 2)
  walk::SimplexPoint where;     ///< the walker's P for any K (K = 3: tetrahedron, 4 barycentrics)
  walk::SimplexPoint proxy_at;  ///< the proxy's point for any K
};

/// How the loop kept time (microseconds unless said otherwise).
struct LoopStats {
  long long ticks = 0;     ///< ticks run
  double elapsed_s = 0;    ///< wall-clock time from the first to the last tick
  double achieved_hz = 0;  ///< (ticks − 1) / elapsed
  /// \var period_mean_us
  /// mean time from one tick's start to the next's
  /// \var period_jitter_us
  /// standard deviation of that period
  double period_mean_us = 0, period_jitter_us = 0, period_max_us = 0;  ///< longest period
  /// \var work_p50_us
  /// median of the tick's own work (its time, without the wait for the next deadline)
  /// \var work_p99_us
  /// 99th percentile of that work
  double work_p50_us = 0, work_p99_us = 0, work_max_us = 0;  ///< longest work of a tick
  long long late_ticks = 0;  ///< ticks that started more than one period after their deadline
  bool realtime = false;     ///< the loop thread ran with SCHED_FIFO
};

/// What the render thread reads: the newest tick.
struct Snapshot {
  long long tick = -1;       ///< −1: no tick yet
  double t = 0;              ///< loop time of the tick (seconds)
  Contact contact;           ///< what the tick computed
  walk::SurfacePoint p;      ///< P (K = 2)
  walk::SimplexPoint where;  ///< P for any K
  int dimension = 0;         ///< N; frame filled when N <= kSnapshotDim
  std::array<double, kSnapshotDim * kSnapshotDim> rotation{};  ///< row-major N×N
  std::array<double, kSnapshotDim> origin{};                   ///< P in R^N (the first N entries)
  double achieved_hz = 0;                                      ///< over the last kLiveEvery ticks
  double work_p99_us = 0;                                      ///< over the last kWorkWindow ticks
};

/// The haptic servo loop: a thread that reads the device, ticks the model and sends the force,
/// paced by the wall clock, with the newest state for the render thread.
class ServoLoop {
 public:
  /// \param model   a surface or 3-manifold force model
  /// \param device  must outlive the loop, as the model; the loop owns both while it runs
  /// \throw ArgumentError on bad options
  /// \param opt     rate, duration, recording, scheduling, the device's axes
  ServoLoop(Model& model, Device& device, LoopOptions opt = {});
  /// Stops the loop (as stop()).
  ~ServoLoop();
  /// Not copyable: the thread holds this object.
  ServoLoop(const ServoLoop&) = delete;
  /// Not assignable, as it is not copyable.
  ServoLoop& operator=(const ServoLoop&) = delete;

  /// Start the thread (no-op when running).
  void start();
  /// Ask the thread to stop and wait for it; the device is told zero force.
  void stop();
  /// Wait for a timed run (LoopOptions::seconds) to end.
  void wait();
  /// \return whether the loop thread is running
  bool running() const { return running_.load(std::memory_order_acquire); }

  /// Run `ticks` ticks in the calling thread without pacing (deterministic: tests, benches).
  /// \param ticks  number of ticks
  void run_unpaced(long long ticks);

  /// Newest tick (render thread only).
  /// \return the snapshot (valid until the next call)
  const Snapshot& snapshot() {
    snap_.update();
    return snap_.front();
  }
  /// After the run: statistics, recorded ticks and their walker points in R^N (N per tick).
  /// \return the statistics of the run
  LoopStats stats() const;
  /// \return every tick (LoopOptions::record)
  const std::vector<TickRecord>& records() const { return records_; }
  /// \return P in R^N for every recorded tick, N numbers each
  const std::vector<double>& record_points() const { return points_; }
  /// Non-empty when the loop stopped on bad device input (the device was told zero force).
  /// \return the problem, or empty
  const std::string& error() const { return error_; }

 private:
  bool tick_once(long long k);  // false: stop (error)
  void thread_main();
  void publish(long long k);
  Model* model_;
  Device* device_;
  LoopOptions opt_;
  double dt_;
  std::thread thread_;
  std::atomic<bool> running_{false}, stop_{false}, realtime_{false};
  TripleBuffer<Snapshot> snap_;
  std::vector<TickRecord> records_;
  std::vector<double> points_;
  std::vector<float> work_us_;               // every tick (timed runs) or a window
  std::array<float, kWorkWindow> window_{};  // live percentiles
  std::array<float, kWorkWindow> scratch_{};
  long long ticks_ = 0, late_ = 0;
  double period_sum_ = 0, period_sq_ = 0, period_max_ = 0, elapsed_ = 0;
  double live_hz_ = 0, live_p99_ = 0;
  std::string error_;
};

/// Percentile q (0..1) of values (nearest rank; 0 for none). Reorders `v`.
/// \param v  the values, reordered
/// \param q  the fraction, 0..1
/// \return the value of rank ⌈q·n⌉ counted from 1 (the smallest for q = 0; 0 for no values)
double percentile(std::vector<float>& v, double q);

}  // namespace sw::haptics
