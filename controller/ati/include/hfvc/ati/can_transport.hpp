/// @file
/// @brief How a CAN driver sends and receives frames, independent of the bus back end.
#pragma once

#include <cstdint>
#include <string>

#include "hfvc/ati/can_frame.hpp"

namespace hfvc::ati {

/// Outcome of one transport operation.
enum class CanIoStatus : int {
  kOk = 0,
  kTimeout = 1,  ///< nothing (accepted by the filters) arrived in time
  kError = 2,    ///< a system error, or a malformed frame on the transport
};

/// A CAN bus endpoint. Implementations: SocketCanTransport (real hardware) and UdpCanTransport
/// (one Linux can_frame per UDP datagram, for tests and the simulator). send() and receive()
/// are real-time safe: no allocation, no throw; receive() waits at most @p timeout_ns.
class CanTransport {
 public:
  virtual ~CanTransport() = default;
  virtual CanIoStatus send(const CanFrame& frame) noexcept = 0;
  /// Returns the next frame that passes the transport's filters.
  virtual CanIoStatus receive(CanFrame& frame, std::int64_t timeout_ns) noexcept = 0;
  /// Human-readable endpoint ("socketcan:can0", "udp:127.0.0.1:5000") for messages.
  virtual const std::string& name() const noexcept = 0;
};

}  // namespace hfvc::ati
