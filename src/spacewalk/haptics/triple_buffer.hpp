#pragma once
/// \file triple_buffer.hpp
/// A single-producer single-consumer triple buffer: the servo thread publishes a value every
/// tick and the render thread reads the newest one, neither ever waiting for the other (one
/// atomic exchange each; no locks on the hot path, no allocation after construction).
#include <atomic>

namespace sw::haptics {

/// Three slots of T that one thread writes and another reads without waiting (see the file
/// comment).
template <class T>
class TripleBuffer {
 public:
  /// Three value-initialised slots.
  TripleBuffer() = default;
  /// \param init  the value of every slot (what front() gives before the first publish())
  explicit TripleBuffer(const T& init) : slots_{init, init, init} {}

  /// The producer's slot: fill it, then publish().
  /// \return the back slot
  T& back() { return slots_[back_]; }
  /// Make the back slot the newest value (producer thread only).
  void publish() { back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex; }
  /// Take the newest published value if there is one (consumer thread only).
  /// \return true when front() changed since the last call
  bool update() {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    return true;
  }
  /// The consumer's current value.
  /// \return the value taken by the last update()
  const T& front() const { return slots_[front_]; }

 private:
  static constexpr int kIndex = 3, kFresh = 4;
  T slots_[3]{};
  int back_ = 0, front_ = 1;
  std::atomic<int> middle_{2};
};

}  // namespace sw::haptics
