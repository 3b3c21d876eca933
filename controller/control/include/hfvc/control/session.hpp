/// @file
/// @brief The supervisor: starts and ends an EGM session (RWS, StateMachine Add-In), runs the
/// executor, writes the CSV log, and turns the outcome into a message and an exit code. Runs on
/// the caller's thread; everything that blocks or allocates lives here.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "hfvc/abb/rws_client.hpp"
#include "hfvc/control/executor.hpp"

namespace hfvc::control {

/// CSV log of LogRecords, one line per cycle (docs/controller.md lists the columns).
class CsvLog {
 public:
  /// @throws std::runtime_error naming the file when it cannot be opened.
  explicit CsvLog(const std::string& path);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  void write(const LogRecord& r);
  std::size_t lines() const noexcept { return lines_; }

 private:
  std::FILE* file_ = nullptr;
  std::size_t lines_ = 0;
};

struct SessionSettings {
  /// The robot must send its first EgmRobot within this after the session start [ms].
  std::chrono::milliseconds first_datagram_timeout{10000};
  std::chrono::milliseconds poll_period{10};  ///< supervisor wake-up (log drain, checks)
};

struct SessionResult {
  int exit_code = 0;  ///< 0: clean stop; 1: trip, task error, robot lost; 2: could not start
  std::string message;
  ExecutorReport report;
};

/// Runs @p executor to the end. @param rws nullptr for --no-rws (RAPID started by hand).
/// @param interrupted set by SIGINT / SIGTERM: a clean stop. @param log nullptr for no log.
/// @param say progress lines for the user (never credentials).
/// Controlled stop: EGM_STOP toggled, RAPID stopped; abort: RAPID stopped at once.
SessionResult run_session(Executor& executor, abb::RwsClient* rws,
                          const std::atomic<bool>& interrupted, CsvLog* log,
                          const std::function<void(const std::string&)>& say,
                          const SessionSettings& settings = {});

}  // namespace hfvc::control
