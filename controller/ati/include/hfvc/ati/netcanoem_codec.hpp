/// @file
/// @brief ATI NETCANOEM (Mini-40 over CAN) frames: identifiers, requests, the two-frame gauge
/// reply, calibration rows, counts per unit, status bits and the gauge-to-wrench conversion
/// (ATI manual 9610-05-1030 rev 04; protocols.md section 4). All payloads are big-endian.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "hfvc/ati/can_frame.hpp"
#include "hfvc/ati/netft_config.hpp"

namespace hfvc::ati {

inline constexpr std::uint8_t kNetCanDefaultBaseId = 0x20;  ///< DIP SW2-1 on: IDs 0x200..0x20F
inline constexpr std::uint8_t kNetCanMaxBaseId = 0x7F;      ///< base IDs are 7 bits

/// The 4-bit opcode in the low bits of every identifier.
enum class NetCanOpcode : std::uint8_t {
  kReadGauges = 0x0,          ///< request DLC 0; reply op 0x0 (status, sg0, sg2, sg4) + op 0x1
  kGaugesSecond = 0x1,        ///< second gauge reply frame (sg1, sg3, sg5)
  kReadCalibrationRow = 0x2,  ///< request: 1 byte row; reply ops 0x2, 0x3, 0x4 (2 floats each)
  kCalibrationRowMid = 0x3,
  kCalibrationRowLast = 0x4,
  kReadSerialNumber = 0x5,
  kSetActiveCalibration = 0x6,  ///< request: 1 byte index; reply: 1 byte echo
  kReadCountsPerUnit = 0x7,     ///< reply: CpF u32, CpT u32
  kReadUnitCodes = 0x8,
  kReadDiagnosticAdc = 0x9,
  kReset = 0xC,  ///< no reply
  kSetBaseId = 0xD,
  kSetBaudRate = 0xE,
  kReadFirmwareVersion = 0xF,
};

/// Bits of the 16-bit status word (manual table 4.3).
enum NetCanStatusBit : std::uint16_t {
  kNetCanWatchdogReset = 1u << 0,
  kNetCanAdcTooHigh = 1u << 1,
  kNetCanAdcTooLow = 1u << 2,
  kNetCanGroundOutOfRange = 1u << 3,
  kNetCanSupplyTooHigh = 1u << 4,
  kNetCanSupplyTooLow = 1u << 5,
  kNetCanBadActiveCalibration = 1u << 6,
  kNetCanEepromFailure = 1u << 7,
  kNetCanConfigurationInvalid = 1u << 8,
  kNetCanTemperatureTooHigh = 1u << 11,
  kNetCanTemperatureTooLow = 1u << 12,
  kNetCanBusError = 1u << 14,
  kNetCanAnyError = 1u << 15,
};
/// The bits the manual marks critical ("stop operation").
inline constexpr std::uint16_t kNetCanCriticalMask =
    kNetCanAdcTooHigh | kNetCanAdcTooLow | kNetCanGroundOutOfRange | kNetCanSupplyTooHigh |
    kNetCanSupplyTooLow | kNetCanBadActiveCalibration | kNetCanEepromFailure |
    kNetCanTemperatureTooHigh | kNetCanTemperatureTooLow;

/// Gauges at either rail mean the data are unusable (e.g. a broken cable).
inline constexpr std::int16_t kGaugeRailLow = -32768;
inline constexpr std::int16_t kGaugeRailHigh = 32767;

using Gauges = std::array<std::int16_t, 6>;             ///< sg0..sg5
using CalibrationMatrix = Eigen::Matrix<double, 6, 6>;  ///< rows Fx..Tz, columns sg0..sg5

/// 11-bit identifier (base_id << 4) | opcode.
constexpr std::uint32_t netcan_id(std::uint8_t base_id, NetCanOpcode op) noexcept {
  return (std::uint32_t{base_id} << 4) | static_cast<std::uint32_t>(op);
}

/// A request frame with @p dlc payload bytes (0 or 1 for every opcode the driver uses).
CanFrame make_netcan_request(std::uint8_t base_id, NetCanOpcode op, std::uint8_t dlc = 0,
                             std::uint8_t argument = 0) noexcept;

/// Outcome of feeding a reply frame.
enum class NetCanDecodeStatus : int {
  kPending = 0,    ///< accepted; more frames of this reply are needed
  kComplete = 1,   ///< accepted; the reply is whole
  kForeign = 2,    ///< another identifier (another node or opcode): ignored
  kBadLength = 3,  ///< right identifier, wrong DLC: the frame is malformed
};

/// Reassembles the two-frame gauge reply, in whichever order the frames arrive, into sg0..sg5.
class GaugeReplyAssembler {
 public:
  explicit GaugeReplyAssembler(std::uint8_t base_id = kNetCanDefaultBaseId) noexcept
      : base_id_(base_id) {}
  void reset() noexcept { have_first_ = have_second_ = false; }
  NetCanDecodeStatus feed(const CanFrame& frame) noexcept;
  std::uint16_t status() const noexcept { return status_; }
  const Gauges& gauges() const noexcept { return gauges_; }

 private:
  std::uint8_t base_id_;
  bool have_first_ = false;
  bool have_second_ = false;
  std::uint16_t status_ = 0;
  Gauges gauges_{};
};

/// Reassembles one calibration row (three frames, two float32 each) into six coefficients.
class CalibrationRowAssembler {
 public:
  explicit CalibrationRowAssembler(std::uint8_t base_id = kNetCanDefaultBaseId) noexcept
      : base_id_(base_id) {}
  void reset() noexcept { have_ = 0; }
  NetCanDecodeStatus feed(const CanFrame& frame) noexcept;
  const std::array<float, 6>& row() const noexcept { return row_; }

 private:
  std::uint8_t base_id_;
  unsigned have_ = 0;  ///< bit k: frame with opcode 0x2 + k received
  std::array<float, 6> row_{};
};

/// Decodes the counts-per-unit reply (op 0x7, 8 bytes). kComplete on success.
NetCanDecodeStatus decode_counts_per_unit(const CanFrame& frame, std::uint8_t base_id,
                                          CountsPerUnit& out) noexcept;
/// Decodes the set-active-calibration echo (op 0x6, 1 byte). kComplete on success.
NetCanDecodeStatus decode_calibration_echo(const CanFrame& frame, std::uint8_t base_id,
                                           std::uint8_t& index) noexcept;

/// True if any gauge sits at a rail.
bool gauges_saturated(const Gauges& gauges) noexcept;

/// FT = (C (sg - bias)) with forces divided by CpF and torques by CpT: N and Nm, sensor frame.
Eigen::Matrix<double, 6, 1> gauges_to_wrench(const CalibrationMatrix& C, const Gauges& gauges,
                                             const Gauges& bias,
                                             const CountsPerUnit& counts) noexcept;

}  // namespace hfvc::ati
