/// @file
/// @brief A loopback Robot Web Services (RobotWare 6) server: HTTP digest authentication
/// (RFC 2617, MD5, qop=auth), cookie sessions, and the endpoints of an EGM session through the
/// StateMachine Add-In, with XHTML bodies. Faults: refused credentials, operator mode not AUTO,
/// denied IO writes, IO writes that do not take effect.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace hfvc::sim::abb {

/// Set-up of an RwsServer.
struct RwsServerSettings {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 0;  ///< 0: the OS chooses
  std::string user = "Default User";
  std::string password = "robotics";
  std::string realm = "validusers@robapi.abb";
  std::string operation_mode = "AUTO";  ///< AUTO, MANR or MANF
  bool motors_on = false;
  bool rapid_running = false;
};

/// Callbacks into the robot (the EGM emulator). Called from a server thread, without the
/// server's lock held.
struct RwsHooks {
  std::function<void(const std::string& name, const std::string& old_value,
                     const std::string& new_value)>
      on_signal;
  std::function<void(bool running)> on_rapid;
  std::function<void(bool on)> on_motors;
};

/// Request counters, for tests.
struct RwsServerStatistics {
  std::uint64_t requests = 0;
  std::uint64_t challenges = 0;       ///< 401 answers
  std::uint64_t digest_logins = 0;    ///< requests authenticated by a digest response
  std::uint64_t cookie_requests = 0;  ///< requests authenticated by the session cookie
};

class RwsServer {
 public:
  /// Binds and starts serving. Throws std::invalid_argument for a bad operation mode and
  /// std::runtime_error when the port cannot be bound.
  explicit RwsServer(const RwsServerSettings& settings, RwsHooks hooks = {});
  ~RwsServer();
  RwsServer(const RwsServer&) = delete;
  RwsServer& operator=(const RwsServer&) = delete;

  std::uint16_t port() const noexcept { return port_; }

  void set_operation_mode(const std::string& mode);  ///< AUTO, MANR or MANF
  void set_refuse_credentials(bool refuse);          ///< every login fails with 401
  void set_deny_signal_writes(bool deny);            ///< IO writes answer 403
  void ignore_signal_writes(int count);              ///< the next writes answer 204, no effect
  /// Sets a signal without hooks (e.g. the robot's side).
  void set_signal(const std::string& name, const std::string& value);
  std::string signal(const std::string& name) const;
  bool rapid_running() const;
  bool motors_on() const;
  RwsServerStatistics statistics() const;

 private:
  bool authenticate(const std::string& method, const std::string& target,
                    const std::string& authorization, const std::string& cookie,
                    std::string& set_cookie);

  RwsServerSettings settings_;
  RwsHooks hooks_;
  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  std::uint16_t port_ = 0;

  mutable std::mutex mutex_;
  std::map<std::string, std::string> signals_;
  std::set<std::string> nonces_;
  std::set<std::string> sessions_;
  bool refuse_ = false;
  bool deny_writes_ = false;
  int ignore_writes_ = 0;
  RwsServerStatistics stats_;
};

}  // namespace hfvc::sim::abb
