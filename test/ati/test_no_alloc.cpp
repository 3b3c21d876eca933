// The sensor read and the drivers' steady-state loops do not allocate: every global operator
// new in this binary is counted.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "hfvc/ati/netcanoem_sensor.hpp"
#include "hfvc/ati/rdt_sensor.hpp"
#include "hfvc/ati/udp_can_transport.hpp"
#include "hfvc/sim/ati/netcanoem_responder.hpp"
#include "hfvc/sim/ati/rdt_server.hpp"
#include "utils/alloc_counter.hpp"

namespace hfvc::ati {
namespace {

namespace emu = hfvc::sim::ati;

/// Counts allocations in every thread while @p sensor streams and the test reads it.
std::uint64_t allocations_while_reading(ForceSensor& sensor) {
  WrenchSample s;
  hfvc::test::CountAllocations counter;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  std::uint64_t reads = 0;
  while (std::chrono::steady_clock::now() < end) {
    sensor.read_latest(s);
    ++reads;
  }
  const std::uint64_t allocations = counter.count();
  EXPECT_GT(reads, 1000u);
  EXPECT_GT(s.sequence, 0u);
  return allocations;
}

TEST(NoAllocation, CounterSeesAllocations) {
  hfvc::test::CountAllocations counter;
  hfvc::test::allocate_for_check();
  EXPECT_EQ(counter.count(), 1u);
}

TEST(NoAllocation, RdtReadAndReceiveLoop) {
  emu::RdtServer server({}, emu::constant_wrench(emu::Wrench::Constant(1.0)));
  RdtSettings settings;
  settings.host = "127.0.0.1";
  settings.port = server.port();
  RdtSensor sensor(settings);
  sensor.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(allocations_while_reading(sensor), 0u);
  EXPECT_GT(sensor.stats().samples, 100u);
  sensor.stop();
}

TEST(NoAllocation, NetCanReadAndPollingLoop) {
  emu::NetCanOemResponderSettings responder_settings;
  responder_settings.bit_rate = 1'000'000.0;
  emu::NetCanOemResponder responder(responder_settings,
                                    emu::constant_wrench(emu::Wrench::Constant(1.0)));
  NetCanOemSensor sensor(std::make_unique<UdpCanTransport>(UdpCanSettings{
                             "127.0.0.1", responder.port(), {CanFilter{0x200, 0x7F0}}}),
                         NetCanOemSettings{});
  sensor.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(allocations_while_reading(sensor), 0u);
  EXPECT_GT(sensor.stats().samples, 100u);
  sensor.stop();
}

}  // namespace
}  // namespace hfvc::ati
