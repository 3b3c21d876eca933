/// @file
/// @brief Bus time of classic CAN data frames with 11-bit identifiers, bit stuffing counted
/// exactly on the frame's own bits (CRC-15 included).
#pragma once

#include <cstdint>

namespace hfvc::sim::ati {

/// Bits one standard data frame occupies on the bus, interframe space included: SOF, 11-bit ID,
/// RTR, IDE, r0, DLC, data, CRC-15 (these 34 + 8 dlc bits are subject to stuffing: a complement
/// bit after every 5 equal bits), then CRC delimiter, ACK slot, ACK delimiter, 7-bit EOF and
/// 3-bit intermission: 47 + 8 dlc bits plus the stuff bits.
int can_frame_bits(std::uint32_t id11, std::uint8_t dlc, const std::uint8_t* data) noexcept;

/// Seconds for @p bits at @p bit_rate bit/s.
constexpr double can_bits_to_seconds(int bits, double bit_rate) noexcept {
  return static_cast<double>(bits) / bit_rate;
}

}  // namespace hfvc::sim::ati
