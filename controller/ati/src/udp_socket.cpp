#include "udp_socket.hpp"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace hfvc::ati::detail {

UdpSocket::UdpSocket(const std::string& host, std::uint16_t port)
    : peer_(host + ":" + std::to_string(port)) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  const int rc = getaddrinfo(host.c_str(), service.c_str(), &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw std::runtime_error("cannot resolve host '" + host + "': " + gai_strerror(rc));
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    freeaddrinfo(found);
    throw std::runtime_error("cannot create a UDP socket: " + std::string(std::strerror(errno)));
  }
  const int connected = ::connect(fd_, found->ai_addr, found->ai_addrlen);
  const int err = errno;
  freeaddrinfo(found);
  if (connected != 0) {
    ::close(fd_);
    throw std::runtime_error("cannot connect a UDP socket to " + peer_ + ": " + std::strerror(err));
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::send(const void* data, std::size_t size) noexcept {
  return ::send(fd_, data, size, MSG_NOSIGNAL) == static_cast<ssize_t>(size);
}

int UdpSocket::wait_readable(std::int64_t timeout_ns) noexcept {
  pollfd pfd{fd_, POLLIN, 0};
  timespec ts{static_cast<time_t>(timeout_ns / 1'000'000'000),
              static_cast<long>(timeout_ns % 1'000'000'000)};
  const int rc = ::ppoll(&pfd, 1, &ts, nullptr);
  if (rc < 0) return errno == EINTR ? 0 : -1;
  return rc > 0 ? 1 : 0;
}

ssize_t UdpSocket::receive(void* data, std::size_t capacity) noexcept {
  return ::recv(fd_, data, capacity, MSG_DONTWAIT);
}

}  // namespace hfvc::ati::detail
