/// @file
/// @brief A bounded single-producer/single-consumer ring that never blocks and never allocates
/// after construction (used to hand every sample to a logging or printing thread).
#pragma once

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace hfvc::ati {

/// Lock-free SPSC queue of capacity - 1 elements. push() drops (and counts) when full, so a slow
/// consumer can never stall the producer.
template <typename T>
class SpscRing {
 public:
  /// Allocates the storage. @throws std::invalid_argument if @p capacity < 2.
  explicit SpscRing(std::size_t capacity) : slots_(capacity) {
    if (capacity < 2) throw std::invalid_argument("SpscRing: capacity must be at least 2");
  }

  /// Producer side. Real-time safe. @return false (and counts a drop) when the ring is full.
  bool push(const T& value) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1) % slots_.size();
    if (next == tail_.load(std::memory_order_acquire)) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[head] = value;
    head_.store(next, std::memory_order_release);
    return true;
  }

  /// Consumer side. @return false when empty.
  bool pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail];
    tail_.store((tail + 1) % slots_.size(), std::memory_order_release);
    return true;
  }

  /// Elements the producer could not push because the ring was full.
  std::size_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::vector<T> slots_;
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  std::atomic<std::size_t> dropped_{0};
};

}  // namespace hfvc::ati
