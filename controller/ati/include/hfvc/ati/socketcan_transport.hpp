/// @file
/// @brief CanTransport over Linux SocketCAN raw sockets (real hardware: can0, a USB adapter...).
#pragma once

#include <string>
#include <vector>

#include "hfvc/ati/can_transport.hpp"

namespace hfvc::ati {

/// Settings of SocketCanTransport.
struct SocketCanSettings {
  std::string interface = "can0";
  std::vector<CanFilter> filters;  ///< installed in the kernel (CAN_RAW_FILTER); empty: all
  double send_timeout_s = 0.01;    ///< SO_SNDTIMEO: a full TX queue fails instead of blocking
};

/// A CAN_RAW socket bound to one interface, with kernel filters, a send timeout and receive
/// waits bounded by ppoll(). Bit rate and bus state are set on the interface (ip link), not here.
class SocketCanTransport final : public CanTransport {
 public:
  /// @throws std::runtime_error naming the interface and the system error, e.g. when the kernel
  /// has no AF_CAN ("Address family not supported by protocol") or there is no such interface.
  explicit SocketCanTransport(const SocketCanSettings& settings);
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  CanIoStatus send(const CanFrame& frame) noexcept override;
  CanIoStatus receive(CanFrame& frame, std::int64_t timeout_ns) noexcept override;
  const std::string& name() const noexcept override { return name_; }

 private:
  int fd_ = -1;
  std::string name_;
};

}  // namespace hfvc::ati
