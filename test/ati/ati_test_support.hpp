/// @file
/// @brief Helpers shared by the ATI driver tests: bounded waits and lock-step start-up.
#pragma once

#include <chrono>
#include <functional>
#include <future>
#include <thread>

#include "hfvc/ati/force_sensor.hpp"

namespace hfvc::ati::test {

/// Polls @p done every millisecond for at most @p timeout_s; returns its last value.
inline bool wait_until(const std::function<bool()>& done, double timeout_s = 5.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

/// Starts @p sensor against a lock-step emulator: start() blocks until the first sample, so the
/// simulated clock is advanced (by @p step_s, from @p sim_time) while it waits.
template <typename Emulator>
void start_in_lock_step(ForceSensor& sensor, Emulator& emulator, double& sim_time,
                        double step_s = 0.001) {
  auto started = std::async(std::launch::async, [&sensor] { sensor.start(); });
  while (started.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
    sim_time += step_s;
    emulator.advance_to(sim_time);
  }
  started.get();
}

}  // namespace hfvc::ati::test
