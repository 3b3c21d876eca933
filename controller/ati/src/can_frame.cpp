#include "hfvc/ati/can_frame.hpp"

namespace hfvc::ati {

void encode_linux_can_frame(const CanFrame& frame,
                            std::array<std::uint8_t, kLinuxCanFrameSize>& out) noexcept {
  out.fill(0);
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(frame.id >> (8 * i));
  const std::uint8_t dlc = frame.dlc > 8 ? 8 : frame.dlc;
  out[4] = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) out[8 + i] = frame.data[i];
}

CanDecodeStatus decode_linux_can_frame(const std::uint8_t* bytes, std::size_t size,
                                       CanFrame& out) noexcept {
  if (bytes == nullptr || size != kLinuxCanFrameSize) return CanDecodeStatus::kWrongSize;
  if (bytes[4] > 8) return CanDecodeStatus::kBadDlc;
  out.id = 0;
  for (int i = 0; i < 4; ++i) out.id |= std::uint32_t{bytes[i]} << (8 * i);
  out.dlc = bytes[4];
  out.data.fill(0);
  for (std::uint8_t i = 0; i < out.dlc; ++i) out.data[i] = bytes[8 + i];
  return CanDecodeStatus::kOk;
}

}  // namespace hfvc::ati
