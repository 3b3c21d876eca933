/// @file
/// @brief Per-cycle statistics of the control loop, written by the EGM thread, readable at any
/// time by any thread (relaxed atomics: each counter is exact, a snapshot may mix two cycles).
#pragma once

#include <atomic>
#include <cstdint>

namespace hfvc::control {

struct CycleStatsSnapshot {
  std::uint64_t cycles = 0;         ///< robot datagrams answered
  std::uint64_t missed_cycles = 0;  ///< robot cycles with no datagram (gaps on the robot clock)
  std::uint64_t late_cycles = 0;    ///< cycles whose execution time exceeded the budget
  double last_us = 0;               ///< execution time of the last cycle [us]
  double max_us = 0;                ///< largest execution time [us]
  double mean_us = 0;               ///< mean execution time [us]
};

/// Execution time = from the return of the receive call to the return of the send call.
class CycleStats {
 public:
  explicit CycleStats(double budget_us = 1000.0) : budget_us_(budget_us) {}
  /// EGM thread only. Real-time safe.
  void record(double exec_us, std::uint64_t missed_cycles) noexcept {
    cycles_.fetch_add(1, std::memory_order_relaxed);
    missed_.store(missed_cycles, std::memory_order_relaxed);
    if (exec_us > budget_us_) late_.fetch_add(1, std::memory_order_relaxed);
    const auto ns = static_cast<std::uint64_t>(exec_us * 1e3);
    last_ns_.store(ns, std::memory_order_relaxed);
    sum_ns_.fetch_add(ns, std::memory_order_relaxed);
    if (ns > max_ns_.load(std::memory_order_relaxed)) max_ns_.store(ns, std::memory_order_relaxed);
  }
  CycleStatsSnapshot snapshot() const noexcept {
    CycleStatsSnapshot s;
    s.cycles = cycles_.load(std::memory_order_relaxed);
    s.missed_cycles = missed_.load(std::memory_order_relaxed);
    s.late_cycles = late_.load(std::memory_order_relaxed);
    s.last_us = last_ns_.load(std::memory_order_relaxed) * 1e-3;
    s.max_us = max_ns_.load(std::memory_order_relaxed) * 1e-3;
    s.mean_us = s.cycles ? sum_ns_.load(std::memory_order_relaxed) * 1e-3 / s.cycles : 0.0;
    return s;
  }
  double budget_us() const noexcept { return budget_us_; }

 private:
  double budget_us_;
  std::atomic<std::uint64_t> cycles_{0}, missed_{0}, late_{0}, last_ns_{0}, max_ns_{0}, sum_ns_{0};
};

}  // namespace hfvc::control
