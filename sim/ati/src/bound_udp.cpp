#include "bound_udp.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace hfvc::sim::ati {

BoundUdp::BoundUdp(const std::string& address, std::uint16_t port) {
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(port);
  if (inet_pton(AF_INET, address.c_str(), &local.sin_addr) != 1) {
    throw std::runtime_error("emulator: '" + address + "' is not an IPv4 address");
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("emulator: socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error("emulator: cannot bind " + address + ":" + std::to_string(port) +
                             ": " + std::strerror(err));
  }
  socklen_t len = sizeof local;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len);
  port_ = ntohs(local.sin_port);
}

BoundUdp::~BoundUdp() {
  ::close(fd_);
}

long BoundUdp::receive(void* data, std::size_t capacity, sockaddr_in& from,
                       std::int64_t timeout_ns) noexcept {
  pollfd pfd{fd_, POLLIN, 0};
  timespec ts{static_cast<time_t>(timeout_ns / 1'000'000'000),
              static_cast<long>(timeout_ns % 1'000'000'000)};
  if (::ppoll(&pfd, 1, &ts, nullptr) <= 0) return -1;
  socklen_t len = sizeof from;
  return ::recvfrom(fd_, data, capacity, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
}

void BoundUdp::send_to(const void* data, std::size_t size, const sockaddr_in& to) noexcept {
  ::sendto(fd_, data, size, MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&to), sizeof to);
}

void sleep_until_ns(std::int64_t deadline_ns) noexcept {
  timespec ts{static_cast<time_t>(deadline_ns / 1'000'000'000),
              static_cast<long>(deadline_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

std::int64_t now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace hfvc::sim::ati
