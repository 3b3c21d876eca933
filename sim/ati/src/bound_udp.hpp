/// @file
/// @brief Private: a UDP socket bound to a local address, answering whoever wrote to it.
#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace hfvc::sim::ati {

/// Bound UDP socket (port 0: the OS picks a free one).
class BoundUdp {
 public:
  /// @throws std::runtime_error naming the address and the system error.
  BoundUdp(const std::string& address, std::uint16_t port);
  ~BoundUdp();
  BoundUdp(const BoundUdp&) = delete;
  BoundUdp& operator=(const BoundUdp&) = delete;

  std::uint16_t port() const noexcept { return port_; }
  /// Waits up to @p timeout_ns for one datagram. @return its size, or -1 on timeout/error.
  long receive(void* data, std::size_t capacity, sockaddr_in& from,
               std::int64_t timeout_ns) noexcept;
  void send_to(const void* data, std::size_t size, const sockaddr_in& to) noexcept;

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

/// Sleeps until @p deadline_ns on CLOCK_MONOTONIC (absolute, restarted on EINTR).
void sleep_until_ns(std::int64_t deadline_ns) noexcept;
/// CLOCK_MONOTONIC now, ns.
std::int64_t now_ns() noexcept;

}  // namespace hfvc::sim::ati
