#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "hfvc/ati/socketcan_transport.hpp"
#include "hfvc/ati/udp_can_transport.hpp"

namespace hfvc::ati {
namespace {

TEST(SocketCanTransport, OpeningFailsWithAClearErrorWhenThereIsNoCanSocketOrInterface) {
  // On these machines the kernel refuses AF_CAN; on a CAN-capable kernel the interface does
  // not exist. Either way: an exception naming the interface, never a crash.
  SocketCanSettings settings;
  settings.interface = "hfvcnocan0";
  settings.filters.push_back(CanFilter{0x200, 0x7F0});
  try {
    SocketCanTransport transport(settings);
    FAIL() << "opened a CAN socket on a non-existent interface";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("SocketCAN"), std::string::npos) << message;
    EXPECT_NE(message.find("hfvcnocan0"), std::string::npos) << message;
  }
}

TEST(SocketCanTransport, RejectsBadSettingsBeforeTouchingTheKernel) {
  SocketCanSettings settings;
  settings.interface = "";
  EXPECT_THROW(SocketCanTransport{settings}, std::invalid_argument);
  settings.interface = "an_interface_name_too_long";
  EXPECT_THROW(SocketCanTransport{settings}, std::invalid_argument);
}

/// A bound loopback UDP socket playing the bus peer.
class Peer {
 public:
  Peer() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    timeval tv{2, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~Peer() { ::close(fd_); }
  std::uint16_t port() const { return port_; }
  ssize_t receive(std::uint8_t* data, std::size_t size) {
    socklen_t len = sizeof from_;
    return ::recvfrom(fd_, data, size, 0, reinterpret_cast<sockaddr*>(&from_), &len);
  }
  void reply(const std::uint8_t* data, std::size_t size) {
    ::sendto(fd_, data, size, 0, reinterpret_cast<sockaddr*>(&from_), sizeof from_);
  }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  sockaddr_in from_{};
};

TEST(UdpCanTransport, CarriesOneLinuxCanFramePerDatagram) {
  Peer peer;
  UdpCanTransport transport(UdpCanSettings{"127.0.0.1", peer.port(), {}});
  CanFrame request;
  request.id = 0x206;
  request.dlc = 1;
  request.data[0] = 3;
  ASSERT_EQ(transport.send(request), CanIoStatus::kOk);
  std::uint8_t bytes[64] = {};
  ASSERT_EQ(peer.receive(bytes, sizeof bytes), 16);
  const std::uint8_t expected[16] = {0x06, 0x02, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(std::memcmp(bytes, expected, 16), 0);

  peer.reply(expected, 16);
  CanFrame reply;
  ASSERT_EQ(transport.receive(reply, 1'000'000'000), CanIoStatus::kOk);
  EXPECT_EQ(reply.id, 0x206u);
  EXPECT_EQ(reply.dlc, 1);
  EXPECT_EQ(reply.data[0], 3);
}

TEST(UdpCanTransport, FiltersTimeoutsAndMalformedDatagrams) {
  Peer peer;
  UdpCanTransport transport(UdpCanSettings{"127.0.0.1", peer.port(), {CanFilter{0x200, 0x7F0}}});
  ASSERT_EQ(transport.send(CanFrame{}), CanIoStatus::kOk);
  std::uint8_t bytes[64] = {};
  ASSERT_EQ(peer.receive(bytes, sizeof bytes), 16);

  CanFrame out;
  EXPECT_EQ(transport.receive(out, 2'000'000), CanIoStatus::kTimeout);

  std::uint8_t other_node[16] = {0x10, 0x02, 0, 0, 0};  // id 0x210: filtered out
  std::uint8_t ours[16] = {0x01, 0x02, 0, 0, 0};        // id 0x201: accepted
  peer.reply(other_node, 16);
  peer.reply(ours, 16);
  ASSERT_EQ(transport.receive(out, 1'000'000'000), CanIoStatus::kOk);
  EXPECT_EQ(out.id, 0x201u);

  peer.reply(ours, 5);
  EXPECT_EQ(transport.receive(out, 1'000'000'000), CanIoStatus::kError);
}

TEST(UdpCanTransport, RejectsPortZero) {
  EXPECT_THROW(UdpCanTransport(UdpCanSettings{"127.0.0.1", 0, {}}), std::invalid_argument);
  EXPECT_THROW(UdpCanTransport(UdpCanSettings{"no.such.host.invalid", 5000, {}}),
               std::runtime_error);
}

}  // namespace
}  // namespace hfvc::ati
