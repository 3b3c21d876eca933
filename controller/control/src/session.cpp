#include "hfvc/control/session.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace hfvc::control {
namespace {

using Clock = std::chrono::steady_clock;

std::string describe(const ExecutorReport& r) {
  std::string s = std::string("stopped: ") + to_string(r.cause);
  const bool after_request = r.cause != StopCause::kTrip && r.cause != StopCause::kNone;
  if (after_request && (r.trip == Trip::kSessionEnded || r.trip == Trip::kRobotSilent))
    s += ", then the robot ended the EGM session";
  else if (r.trip != Trip::kNone)
    s += std::string(" (") + to_string(reaction_of(r.trip)) + ": " + r.trip_reason + ")";
  if (!r.task_error.empty()) s += " (" + r.task_error + ")";
  char line[256];
  std::snprintf(line, sizeof(line),
                "; %llu cycles, %llu missed, %llu late, execution mean %.1f us max %.1f us",
                static_cast<unsigned long long>(r.cycles.cycles),
                static_cast<unsigned long long>(r.cycles.missed_cycles),
                static_cast<unsigned long long>(r.cycles.late_cycles), r.cycles.mean_us,
                r.cycles.max_us);
  return s + line;
}

}  // namespace

CsvLog::CsvLog(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
  if (file_ == nullptr)
    throw std::runtime_error("cannot open log file '" + path + "': " + std::strerror(errno));
  std::fputs(
      "cycle,tm_ms,seqno,px,py,pz,qw,qx,qy,qz,cmd_px,cmd_py,cmd_pz,cmd_qw,cmd_qx,cmd_qy,cmd_qz,"
      "fx,fy,fz,tx,ty,tz,n_af,f_set0,f_set1,f_set2,f_set3,f_set4,f_set5,setpoint_id,status,trip,"
      "trip_mask,exec_us\n",
      file_);
}

CsvLog::~CsvLog() {
  std::fclose(file_);
}

void CsvLog::write(const LogRecord& r) {
  std::fprintf(file_, "%llu,%u,%u", static_cast<unsigned long long>(r.cycle), r.tm_ms, r.seqno);
  for (double x : r.p_measured) std::fprintf(file_, ",%.9g", x);
  for (double x : r.q_measured) std::fprintf(file_, ",%.9g", x);
  for (double x : r.p_command) std::fprintf(file_, ",%.9g", x);
  for (double x : r.q_command) std::fprintf(file_, ",%.9g", x);
  for (double x : r.T_w_ext) std::fprintf(file_, ",%.6g", x);
  std::fprintf(file_, ",%d", r.n_af);
  for (double x : r.a_f_set) std::fprintf(file_, ",%.6g", x);
  std::fprintf(file_, ",%llu,%s,%s,%u,%.2f\n", static_cast<unsigned long long>(r.setpoint_id),
               to_string(r.status), r.trip == Trip::kNone ? "none" : reason_of(r.trip), r.trip_mask,
               r.exec_us);
  ++lines_;
}

SessionResult run_session(Executor& executor, abb::RwsClient* rws,
                          const std::atomic<bool>& interrupted, CsvLog* log,
                          const std::function<void(const std::string&)>& say,
                          const SessionSettings& settings) {
  SessionResult result;
  auto drain = [&] {
    executor.drain([&](const LogRecord& r) {
      if (log != nullptr) log->write(r);
    });
  };
  auto end = [&](int code, const std::string& message) {
    executor.finish();
    executor.join();
    drain();
    result.report = executor.report();
    result.exit_code = code;
    result.message = message;
    return result;
  };

  executor.start();
  if (rws != nullptr) {
    try {
      say("RWS: starting the EGM session (StateMachine Add-In)");
      rws->start_egm_session();
    } catch (const abb::RwsError& e) {
      return end(2, std::string("cannot start the EGM session over RWS: ") + e.what());
    }
  }
  const Clock::time_point started = Clock::now();
  bool announced = false;
  while (!executor.finished()) {
    std::this_thread::sleep_for(settings.poll_period);
    drain();
    if (!executor.active()) {
      if (interrupted.load()) return end(0, "interrupted before the robot started streaming");
      if (Clock::now() - started > settings.first_datagram_timeout) {
        if (rws != nullptr) {
          try {
            rws->stop_egm_session();
          } catch (const abb::RwsError&) {  // reported below; the robot never streamed
          }
        }
        return end(1,
                   "no EGM datagram from the robot within the start timeout: check the UdpUc "
                   "device's remote address and port, and that EGMRunPose is running");
      }
      continue;
    }
    if (!announced) say("EGM: robot streaming, control active"), announced = true;
    if (interrupted.load()) executor.request_stop();
    if (!executor.stopping()) continue;
    // A stop: end the session while the EGM thread holds the robot.
    std::string rws_error;
    if (rws != nullptr) {
      try {
        if (executor.reaction() == Reaction::kAbort) {
          say("RWS: abort, stopping RAPID");
          rws->stop_rapid();
        } else {
          say("RWS: ending the EGM session (EGM_STOP, RAPID stop)");
          rws->stop_egm_session();
        }
      } catch (const abb::RwsError& e) {
        rws_error = std::string("; ending the session over RWS failed: ") + e.what();
      }
      executor.finish();
    }
    executor.join();
    drain();
    result.report = executor.report();
    const StopCause c = result.report.cause;
    // Once we asked for the stop, the robot ending its session (or going quiet) is expected.
    const Trip t = result.report.trip;
    const bool expected_end =
        t == Trip::kNone || t == Trip::kSessionEnded || t == Trip::kRobotSilent;
    const bool clean =
        (c == StopCause::kUser || c == StopCause::kTaskFinished || c == StopCause::kLimit) &&
        expected_end && rws_error.empty();
    result.exit_code = clean ? 0 : 1;
    result.message = describe(result.report) + rws_error;
    return result;
  }
  executor.join();
  drain();
  result.report = executor.report();
  result.exit_code = result.report.cause == StopCause::kLimit ? 0 : 1;
  result.message = describe(result.report);
  return result;
}

}  // namespace hfvc::control
