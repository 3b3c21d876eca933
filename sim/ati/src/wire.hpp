/// @file
/// @brief Private: the emulators' own byte-level wire helpers (big-endian ATI payloads and the
/// 16-byte Linux can_frame). Written independently of controller/ on purpose, so that tests of
/// the drivers against the emulators check two implementations of protocols.md against each other.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace hfvc::sim::ati::wire {

inline void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v & 0xFF);
}
inline void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
inline std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] << 8 | p[1]);
}
inline std::uint32_t get_u32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | p[i];
  return v;
}

/// A classic CAN frame as the emulators see it.
struct Frame {
  std::uint32_t can_id = 0;  ///< identifier plus Linux's EFF/RTR/ERR flag bits
  std::uint8_t len = 0;
  std::array<std::uint8_t, 8> bytes{};
};

inline constexpr std::size_t kFrameBytes = 16;

/// Linux struct can_frame on x86-64: can_id u32 little-endian, can_dlc, 3 pad, data[8].
inline void pack_frame(const Frame& f, std::array<std::uint8_t, kFrameBytes>& out) {
  out.fill(0);
  out[0] = static_cast<std::uint8_t>(f.can_id);
  out[1] = static_cast<std::uint8_t>(f.can_id >> 8);
  out[2] = static_cast<std::uint8_t>(f.can_id >> 16);
  out[3] = static_cast<std::uint8_t>(f.can_id >> 24);
  out[4] = f.len;
  for (int i = 0; i < f.len && i < 8; ++i) out[8 + i] = f.bytes[i];
}

inline bool unpack_frame(const std::uint8_t* in, std::size_t size, Frame& f) {
  if (size != kFrameBytes || in[4] > 8) return false;
  f.can_id = std::uint32_t{in[0]} | std::uint32_t{in[1]} << 8 | std::uint32_t{in[2]} << 16 |
             std::uint32_t{in[3]} << 24;
  f.len = in[4];
  f.bytes.fill(0);
  for (int i = 0; i < f.len; ++i) f.bytes[i] = in[8 + i];
  return true;
}

}  // namespace hfvc::sim::ati::wire
