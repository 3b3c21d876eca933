/// @file
/// @brief Private: a connected IPv4 UDP socket with nanosecond-resolution waits.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace hfvc::ati::detail {

/// Owns one UDP socket connected to a peer: send() goes to the peer and only the peer's
/// datagrams are received (the Net F/T answers the request's source address and port).
class UdpSocket {
 public:
  /// Resolves @p host (name or dotted quad) and connects. @throws std::runtime_error naming the
  /// host and the system error.
  UdpSocket(const std::string& host, std::uint16_t port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Sends one datagram. @return false on a system error.
  bool send(const void* data, std::size_t size) noexcept;
  /// Waits until a datagram can be read. @return 1 ready, 0 timed out, -1 error.
  int wait_readable(std::int64_t timeout_ns) noexcept;
  /// Reads one datagram without blocking. @return its size, or -1 if none (or an error such as
  /// ECONNREFUSED from an ICMP port-unreachable).
  ssize_t receive(void* data, std::size_t capacity) noexcept;

  /// "host:port" as given, for error messages.
  const std::string& peer() const noexcept { return peer_; }

 private:
  int fd_ = -1;
  std::string peer_;
};

}  // namespace hfvc::ati::detail
