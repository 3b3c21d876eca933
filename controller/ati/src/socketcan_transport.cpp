#include "hfvc/ati/socketcan_transport.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace hfvc::ati {

static_assert(sizeof(can_frame) == kLinuxCanFrameSize, "struct can_frame is not 16 bytes");

namespace {

[[noreturn]] void fail(int fd, const std::string& what) {
  const int err = errno;
  if (fd >= 0) ::close(fd);
  throw std::runtime_error(what + ": " + std::strerror(err));
}

}  // namespace

SocketCanTransport::SocketCanTransport(const SocketCanSettings& settings)
    : name_("socketcan:" + settings.interface) {
  if (settings.interface.empty() || settings.interface.size() >= IFNAMSIZ) {
    throw std::invalid_argument("SocketCanTransport: interface name '" + settings.interface +
                                "' is empty or longer than " + std::to_string(IFNAMSIZ - 1));
  }
  if (!(settings.send_timeout_s > 0.0)) {
    throw std::invalid_argument("SocketCanTransport: send_timeout_s must be > 0");
  }
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    fail(-1, "SocketCAN: cannot open a raw CAN socket for '" + settings.interface +
                 "' (socket(PF_CAN, SOCK_RAW, CAN_RAW); this kernel may lack AF_CAN support, use "
                 "the UDP CAN transport instead)");
  }
  const unsigned index = if_nametoindex(settings.interface.c_str());
  if (index == 0) fail(fd_, "SocketCAN: no CAN interface '" + settings.interface + "'");

  if (!settings.filters.empty()) {
    std::vector<can_filter> filters;
    for (const CanFilter& f : settings.filters) filters.push_back(can_filter{f.id, f.mask});
    if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                   static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0) {
      fail(fd_, "SocketCAN: cannot install receive filters on '" + settings.interface + "'");
    }
  }
  timeval send_timeout{};
  send_timeout.tv_sec = static_cast<time_t>(settings.send_timeout_s);
  send_timeout.tv_usec = static_cast<suseconds_t>(
      (settings.send_timeout_s - static_cast<double>(send_timeout.tv_sec)) * 1e6);
  if (setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &send_timeout, sizeof send_timeout) != 0) {
    fail(fd_, "SocketCAN: cannot set the send timeout on '" + settings.interface + "'");
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    fail(fd_, "SocketCAN: cannot bind to '" + settings.interface + "'");
  }
}

SocketCanTransport::~SocketCanTransport() {
  if (fd_ >= 0) ::close(fd_);
}

CanIoStatus SocketCanTransport::send(const CanFrame& frame) noexcept {
  can_frame raw{};
  raw.can_id = frame.id;
  raw.can_dlc = frame.dlc > 8 ? 8 : frame.dlc;
  std::memcpy(raw.data, frame.data.data(), raw.can_dlc);
  return ::write(fd_, &raw, sizeof raw) == static_cast<ssize_t>(sizeof raw) ? CanIoStatus::kOk
                                                                            : CanIoStatus::kError;
}

CanIoStatus SocketCanTransport::receive(CanFrame& frame, std::int64_t timeout_ns) noexcept {
  pollfd pfd{fd_, POLLIN, 0};
  timespec ts{static_cast<time_t>(timeout_ns / 1'000'000'000),
              static_cast<long>(timeout_ns % 1'000'000'000)};
  const int ready = ::ppoll(&pfd, 1, &ts, nullptr);
  if (ready == 0 || (ready < 0 && errno == EINTR)) return CanIoStatus::kTimeout;
  if (ready < 0) return CanIoStatus::kError;
  can_frame raw{};
  if (::read(fd_, &raw, sizeof raw) != static_cast<ssize_t>(sizeof raw) || raw.can_dlc > 8) {
    return CanIoStatus::kError;
  }
  frame.id = raw.can_id;
  frame.dlc = raw.can_dlc;
  frame.data.fill(0);
  std::memcpy(frame.data.data(), raw.data, raw.can_dlc);
  return CanIoStatus::kOk;
}

}  // namespace hfvc::ati
