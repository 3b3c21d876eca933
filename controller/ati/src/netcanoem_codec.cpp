#include "hfvc/ati/netcanoem_codec.hpp"

#include <cstring>

#include "big_endian.hpp"

namespace hfvc::ati {
namespace {

using detail::load_be16;
using detail::load_be32;

/// The opcode of @p frame if it is a standard frame of node @p base_id, else -1.
int opcode_of(const CanFrame& frame, std::uint8_t base_id) noexcept {
  if (frame.id & (kCanEffFlag | kCanRtrFlag | kCanErrFlag)) return -1;
  if ((frame.id & kCanSffMask) >> 4 != base_id) return -1;
  return static_cast<int>(frame.id & 0xFu);
}

float load_be_float(const std::uint8_t* p) noexcept {
  const std::uint32_t bits = load_be32(p);
  float value = 0.0F;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace

CanFrame make_netcan_request(std::uint8_t base_id, NetCanOpcode op, std::uint8_t dlc,
                             std::uint8_t argument) noexcept {
  CanFrame frame;
  frame.id = netcan_id(base_id, op);
  frame.dlc = dlc > 8 ? 8 : dlc;
  if (frame.dlc > 0) frame.data[0] = argument;
  return frame;
}

NetCanDecodeStatus GaugeReplyAssembler::feed(const CanFrame& frame) noexcept {
  const int op = opcode_of(frame, base_id_);
  if (op == static_cast<int>(NetCanOpcode::kReadGauges)) {
    if (frame.dlc != 8) return NetCanDecodeStatus::kBadLength;
    status_ = load_be16(&frame.data[0]);
    for (int k = 0; k < 3; ++k) {
      gauges_[2 * k] = static_cast<std::int16_t>(load_be16(&frame.data[2 + 2 * k]));
    }
    have_first_ = true;
  } else if (op == static_cast<int>(NetCanOpcode::kGaugesSecond)) {
    if (frame.dlc != 6) return NetCanDecodeStatus::kBadLength;
    for (int k = 0; k < 3; ++k) {
      gauges_[2 * k + 1] = static_cast<std::int16_t>(load_be16(&frame.data[2 * k]));
    }
    have_second_ = true;
  } else {
    return NetCanDecodeStatus::kForeign;
  }
  return have_first_ && have_second_ ? NetCanDecodeStatus::kComplete : NetCanDecodeStatus::kPending;
}

NetCanDecodeStatus CalibrationRowAssembler::feed(const CanFrame& frame) noexcept {
  const int op = opcode_of(frame, base_id_);
  const int part = op - static_cast<int>(NetCanOpcode::kReadCalibrationRow);
  if (part < 0 || part > 2) return NetCanDecodeStatus::kForeign;
  if (frame.dlc != 8) return NetCanDecodeStatus::kBadLength;
  row_[2 * part] = load_be_float(&frame.data[0]);
  row_[2 * part + 1] = load_be_float(&frame.data[4]);
  have_ |= 1u << part;
  return have_ == 0x7u ? NetCanDecodeStatus::kComplete : NetCanDecodeStatus::kPending;
}

NetCanDecodeStatus decode_counts_per_unit(const CanFrame& frame, std::uint8_t base_id,
                                          CountsPerUnit& out) noexcept {
  if (opcode_of(frame, base_id) != static_cast<int>(NetCanOpcode::kReadCountsPerUnit)) {
    return NetCanDecodeStatus::kForeign;
  }
  if (frame.dlc != 8) return NetCanDecodeStatus::kBadLength;
  out.counts_per_force = load_be32(&frame.data[0]);
  out.counts_per_torque = load_be32(&frame.data[4]);
  return NetCanDecodeStatus::kComplete;
}

NetCanDecodeStatus decode_calibration_echo(const CanFrame& frame, std::uint8_t base_id,
                                           std::uint8_t& index) noexcept {
  if (opcode_of(frame, base_id) != static_cast<int>(NetCanOpcode::kSetActiveCalibration)) {
    return NetCanDecodeStatus::kForeign;
  }
  if (frame.dlc != 1) return NetCanDecodeStatus::kBadLength;
  index = frame.data[0];
  return NetCanDecodeStatus::kComplete;
}

bool gauges_saturated(const Gauges& gauges) noexcept {
  for (const std::int16_t g : gauges) {
    if (g == kGaugeRailLow || g == kGaugeRailHigh) return true;
  }
  return false;
}

Eigen::Matrix<double, 6, 1> gauges_to_wrench(const CalibrationMatrix& C, const Gauges& gauges,
                                             const Gauges& bias,
                                             const CountsPerUnit& counts) noexcept {
  Eigen::Matrix<double, 6, 1> sg;
  for (int i = 0; i < 6; ++i) sg[i] = static_cast<double>(gauges[i]) - static_cast<double>(bias[i]);
  Eigen::Matrix<double, 6, 1> w = C * sg;
  w.head<3>() /= counts.counts_per_force;
  w.tail<3>() /= counts.counts_per_torque;
  return w;
}

}  // namespace hfvc::ati
