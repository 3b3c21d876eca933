#include "hfvc/sim/ati/can_bus_timing.hpp"

#include <array>

namespace hfvc::sim::ati {
namespace {

/// Up to 34 + 64 = 98 bits from SOF to the end of the CRC.
struct BitString {
  std::array<std::uint8_t, 128> bits{};
  int size = 0;
  void push(std::uint32_t value, int count) {
    for (int i = count - 1; i >= 0; --i)
      bits[size++] = static_cast<std::uint8_t>((value >> i) & 1u);
  }
};

}  // namespace

int can_frame_bits(std::uint32_t id11, std::uint8_t dlc, const std::uint8_t* data) noexcept {
  if (dlc > 8) dlc = 8;
  BitString s;
  s.push(0, 1);  // SOF (dominant)
  s.push(id11 & 0x7FF, 11);
  s.push(0, 1);  // RTR: data frame
  s.push(0, 1);  // IDE: standard
  s.push(0, 1);  // r0
  s.push(dlc, 4);
  for (int i = 0; i < dlc; ++i) s.push(data[i], 8);
  std::uint32_t crc = 0;  // CRC-15/CAN, polynomial 0x4599, over SOF..data
  for (int i = 0; i < s.size; ++i) {
    const std::uint32_t next = s.bits[i] ^ ((crc >> 14) & 1u);
    crc = (crc << 1) & 0x7FFF;
    if (next) crc ^= 0x4599;
  }
  s.push(crc, 15);
  int stuffed = 0;
  int run = 0;
  std::uint8_t previous = 2;
  for (int i = 0; i < s.size; ++i) {
    run = s.bits[i] == previous ? run + 1 : 1;
    previous = s.bits[i];
    if (run == 5) {  // a complement bit is inserted; it starts a new run
      ++stuffed;
      previous = static_cast<std::uint8_t>(1 - previous);
      run = 1;
    }
  }
  return s.size + stuffed + 1 + 1 + 1 + 7 + 3;
}

}  // namespace hfvc::sim::ati
