/// @file
/// @brief A classic CAN frame and its Linux `struct can_frame` byte layout (16 bytes, x86-64),
/// which is also what the UDP CAN transport carries (protocols.md section 4).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace hfvc::ati {

inline constexpr std::size_t kLinuxCanFrameSize = 16;      ///< sizeof(struct can_frame)
inline constexpr std::uint32_t kCanEffFlag = 0x80000000u;  ///< can_id: extended 29-bit frame
inline constexpr std::uint32_t kCanRtrFlag = 0x40000000u;  ///< can_id: remote request
inline constexpr std::uint32_t kCanErrFlag = 0x20000000u;  ///< can_id: error frame
inline constexpr std::uint32_t kCanSffMask = 0x000007FFu;  ///< standard 11-bit identifier

/// One classic CAN frame. @p id is Linux's can_id: the identifier plus the flag bits above.
struct CanFrame {
  std::uint32_t id = 0;
  std::uint8_t dlc = 0;  ///< data length, 0..8
  std::array<std::uint8_t, 8> data{};
};

/// Outcome of decoding a Linux can_frame.
enum class CanDecodeStatus : int {
  kOk = 0,
  kWrongSize = 1,  ///< not 16 bytes
  kBadDlc = 2,     ///< can_dlc > 8
};

/// Writes @p frame as Linux lays out struct can_frame on x86-64: can_id u32 little-endian,
/// can_dlc u8, 3 zero pad bytes, data[8] (bytes past dlc are zero).
void encode_linux_can_frame(const CanFrame& frame,
                            std::array<std::uint8_t, kLinuxCanFrameSize>& out) noexcept;
/// Parses 16 bytes laid out as struct can_frame; data bytes past dlc are cleared.
CanDecodeStatus decode_linux_can_frame(const std::uint8_t* bytes, std::size_t size,
                                       CanFrame& out) noexcept;

/// An acceptance filter as in SocketCAN: a frame passes when (id & mask) == (filter_id & mask).
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool accepts(std::uint32_t frame_id) const noexcept { return (frame_id & mask) == (id & mask); }
};

}  // namespace hfvc::ati
