// The sensor read and the drivers' steady-state loops do not allocate: every global operator
// new in this binary is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>
#include <thread>

#include "hfvc/ati/netcanoem_sensor.hpp"
#include "hfvc/ati/rdt_sensor.hpp"
#include "hfvc/ati/udp_can_transport.hpp"
#include "hfvc/sim/ati/netcanoem_responder.hpp"
#include "hfvc/sim/ati/rdt_server.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace hfvc::ati {
namespace {

namespace emu = hfvc::sim::ati;

/// Counts allocations in every thread while @p sensor streams and the test reads it.
std::uint64_t allocations_while_reading(ForceSensor& sensor) {
  WrenchSample s;
  g_allocations.store(0);
  g_counting.store(true);
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  std::uint64_t reads = 0;
  while (std::chrono::steady_clock::now() < end) {
    sensor.read_latest(s);
    ++reads;
  }
  g_counting.store(false);
  EXPECT_GT(reads, 1000u);
  EXPECT_GT(s.sequence, 0u);
  return g_allocations.load();
}

TEST(NoAllocation, CounterSeesAllocations) {
  g_allocations.store(0);
  g_counting.store(true);
  auto* p = new int(3);
  g_counting.store(false);
  delete p;
  EXPECT_EQ(g_allocations.load(), 1u);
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
