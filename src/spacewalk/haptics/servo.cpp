#include <spacewalk/haptics/servo.hpp>

#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>

#include <pthread.h>
#include <sched.h>

namespace sw::haptics {

namespace {

double now_s() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

timespec to_timespec(double s) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(std::floor(s));
  ts.tv_nsec = static_cast<long>((s - std::floor(s)) * 1e9);
  if (ts.tv_nsec >= 1'000'000'000L) ts.tv_sec += 1, ts.tv_nsec -= 1'000'000'000L;
  return ts;
}

}  // namespace

double percentile(std::vector<float>& v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(std::ceil(q * double(v.size()))) - (q > 0));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

void validate(const LoopOptions& o) {
  if (!std::isfinite(o.rate_hz) || o.rate_hz <= 0 || o.rate_hz > kMaxRate)
    throw ArgumentError(
        fmt::format("haptic rate must be in (0, {:g}] Hz (got {})", kMaxRate, o.rate_hz));
  if (!std::isfinite(o.seconds) || o.seconds < 0)
    throw ArgumentError(fmt::format("haptic seconds must be >= 0 (got {})", o.seconds));
  if (o.record && o.seconds <= 0)
    throw ArgumentError("haptic recording needs a run length (seconds > 0)");
  if (o.seconds * o.rate_hz > double(kMaxRecordedTicks))
    throw ArgumentError(fmt::format("haptic run of {:g} s at {:g} Hz is more than {} ticks",
                                    o.seconds, o.rate_hz, kMaxRecordedTicks));
  const Mat3& r = o.device_to_view;
  if (!r.allFinite() || !(r.transpose() * r).isApprox(Mat3::Identity(), 1e-9) ||
      std::abs(r.determinant() - 1) > 1e-9)
    throw ArgumentError("haptic device-to-view map must be a rotation");
}

ServoLoop::ServoLoop(Model& model, Device& device, LoopOptions opt)
    : model_(&model), device_(&device), opt_(opt) {
  validate(opt_);
  dt_ = 1.0 / opt_.rate_hz;
  if (opt_.seconds > 0) {
    const auto n = static_cast<size_t>(std::llround(opt_.seconds * opt_.rate_hz)) + 1;
    work_us_.reserve(n);
    if (opt_.record) {
      records_.reserve(n);
      points_.reserve(n * size_t(model.walker().frame().dimension()));
    }
  }
}

ServoLoop::~ServoLoop() {
  stop();
}

void ServoLoop::publish(long long k) {
  Snapshot& s = snap_.back();
  s.tick = k;
  s.t = double(k) * dt_;
  s.contact = model_->last();
  s.p = model_->walker().position();
  s.where = model_->walker().where();
  const ViewFrame& f = model_->walker().frame();
  const int n = f.dimension();
  s.dimension = n;
  if (n <= kSnapshotDim) {
    for (int i = 0; i < n; ++i) {
      s.origin[size_t(i)] = f.origin[i];
      for (int j = 0; j < n; ++j) s.rotation[size_t(i * n + j)] = f.rotation(i, j);
    }
  }
  s.achieved_hz = live_hz_;
  s.work_p99_us = live_p99_;
  snap_.publish();
}

bool ServoLoop::tick_once(long long k) {
  const double t = double(k) * dt_;
  try {
    const Vec3 probe = opt_.device_to_view * device_->position(t, dt_);
    const Contact& c = model_->tick(probe, dt_);
    device_->apply(opt_.device_to_view.transpose() * c.force);
    if (opt_.record && records_.size() < records_.capacity()) {
      TickRecord r;
      r.t = t;
      r.probe = c.probe;
      r.proxy = c.proxy;
      r.force = c.force;
      r.touching = c.touching;
      r.at = c.at;
      r.p = model_->walker().position();
      r.where = model_->walker().where();
      r.proxy_at = c.where;
      records_.push_back(r);
      const ViewFrame& f = model_->walker().frame();
      points_.insert(points_.end(), f.origin.data(), f.origin.data() + f.origin.size());
    }
  } catch (const Error& e) {
    device_->apply(Vec3::Zero());  // bad input: release the device before anything else
    error_ = fmt::format("tick {} (t = {:.4f} s): {}", k, t, e.what());
    return false;
  }
  publish(k);
  return true;
}

void ServoLoop::run_unpaced(long long ticks) {
  for (long long k = 0; k < ticks; ++k) {
    const double a = now_s();
    const bool ok = tick_once(ticks_);
    const float w = float((now_s() - a) * 1e6);
    if (work_us_.size() < work_us_.capacity() || opt_.seconds <= 0) work_us_.push_back(w);
    ++ticks_;
    if (!ok) break;
  }
}

void ServoLoop::thread_main() {
  if (opt_.realtime) {
    sched_param sp{};
    sp.sched_priority = kRealtimePriority;
    realtime_.store(pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0);
  }
  const double start = now_s();
  double deadline = start, prev = start, last = start;
  const long long end_tick =
      opt_.seconds > 0 ? std::llround(opt_.seconds * opt_.rate_hz) + 1 : (1LL << 62);
  double window_start = start;
  long long window_ticks = 0;
  for (long long k = 0; k < end_tick && !stop_.load(std::memory_order_relaxed); ++k) {
    const timespec ts = to_timespec(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
    const double a = now_s();
    if (k > 0) {
      const double p = a - prev;
      period_sum_ += p, period_sq_ += p * p, period_max_ = std::max(period_max_, p);
    }
    prev = a;
    last = a;
    if (a - deadline > dt_) ++late_;
    const bool ok = tick_once(k);
    const float w = float((now_s() - a) * 1e6);
    if (opt_.seconds > 0) work_us_.push_back(w);
    window_[size_t(k % kWorkWindow)] = w;
    ++ticks_;
    if (++window_ticks == kLiveEvery) {
      // Live figures for the viewer, every kLiveEvery ticks (O(window), not every tick).
      const auto n = size_t(std::min<long long>(ticks_, kWorkWindow));
      std::copy(window_.begin(), window_.begin() + long(n), scratch_.begin());
      const size_t q = std::min(n - 1, n * 99 / 100);
      std::nth_element(scratch_.begin(), scratch_.begin() + long(q), scratch_.begin() + long(n));
      live_p99_ = scratch_[q];
      live_hz_ = double(window_ticks) / std::max(a - window_start, 1e-9);
      window_start = a, window_ticks = 0;
    }
    if (!ok) break;
    deadline += dt_;
    // Fallen behind by more than a period (a stall): resynchronise instead of bursting.
    if (now_s() - deadline > dt_) deadline = now_s();
  }
  elapsed_ = last - start;
  device_->apply(Vec3::Zero());
  running_.store(false, std::memory_order_release);
}

void ServoLoop::start() {
  if (running()) return;
  if (thread_.joinable()) thread_.join();
  stop_.store(false);
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { thread_main(); });
}

void ServoLoop::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void ServoLoop::wait() {
  if (thread_.joinable()) thread_.join();
}

LoopStats ServoLoop::stats() const {
  LoopStats s;
  s.ticks = ticks_;
  s.elapsed_s = elapsed_;
  s.late_ticks = late_;
  s.realtime = realtime_.load();
  if (ticks_ > 1 && elapsed_ > 0) {
    const double n = double(ticks_ - 1);
    s.achieved_hz = n / elapsed_;
    const double mean = period_sum_ / n;
    s.period_mean_us = mean * 1e6;
    s.period_jitter_us = std::sqrt(std::max(0.0, period_sq_ / n - mean * mean)) * 1e6;
    s.period_max_us = period_max_ * 1e6;
  }
  std::vector<float> w = work_us_;
  if (w.empty())
    w.assign(window_.begin(), window_.begin() + std::min<long long>(ticks_, kWorkWindow));
  s.work_p50_us = percentile(w, 0.5);
  s.work_p99_us = percentile(w, 0.99);
  s.work_max_us = w.empty() ? 0 : *std::max_element(w.begin(), w.end());
  return s;
}

}  // namespace sw::haptics
