/// @file
/// @brief ATI Net F/T Raw Data Transfer (RDT) wire format: the 8-byte request and the 36-byte
/// response record, both big-endian (protocols.md section 3).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace hfvc::ati {

inline constexpr std::uint16_t kRdtPort = 49152;                 ///< the sensor's RDT UDP port
inline constexpr std::uint16_t kRdtCommandHeader = 0x1234;       ///< first field of every request
inline constexpr std::size_t kRdtRequestSize = 8;                ///< bytes in a request
inline constexpr std::size_t kRdtRecordSize = 36;                ///< bytes in a response record
inline constexpr double kRdtDefaultCountsPerUnit = 1'000'000.0;  ///< Net F/T factory default

/// RDT command codes.
enum class RdtCommand : std::uint16_t {
  kStopStreaming = 0x0000,
  kStartRealTime = 0x0002,  ///< high-speed real-time streaming (what every driver uses)
  kStartBuffered = 0x0003,
  kResetThresholdLatch = 0x0041,
  kSetSoftwareBias = 0x0042,  ///< the sensor subtracts its current load from what it sends
};

/// A request as sent on the wire.
struct RdtRequest {
  std::uint16_t header = kRdtCommandHeader;
  RdtCommand command = RdtCommand::kStopStreaming;
  std::uint32_t sample_count = 0;  ///< records to send; 0 = until stopped
};

/// One decoded response record: gauges already combined into counts by the sensor.
struct RdtRecord {
  std::uint32_t rdt_sequence = 0;        ///< +1 per RDT datagram
  std::uint32_t ft_sequence = 0;         ///< the sensor's internal sample counter
  std::uint32_t status = 0;              ///< 0 = OK; any nonzero value is an error (bit 31: error)
  std::array<std::int32_t, 6> counts{};  ///< Fx, Fy, Fz, Tx, Ty, Tz in counts
};

/// Outcome of decoding.
enum class RdtDecodeStatus : int {
  kOk = 0,
  kWrongSize = 1,  ///< not exactly the expected number of bytes (the datagram is dropped)
  kBadHeader = 2,  ///< request only: the first field is not 0x1234
};

/// Writes @p request into @p out in network byte order (sample_count as a full uint32).
void encode_rdt_request(const RdtRequest& request,
                        std::array<std::uint8_t, kRdtRequestSize>& out) noexcept;
/// Parses a request (emulator side and fuzzing). Unknown command codes are passed through.
RdtDecodeStatus decode_rdt_request(const std::uint8_t* data, std::size_t size,
                                   RdtRequest& out) noexcept;
/// Writes @p record as a 36-byte response record.
void encode_rdt_record(const RdtRecord& record,
                       std::array<std::uint8_t, kRdtRecordSize>& out) noexcept;
/// Parses a datagram that must be exactly one 36-byte record.
RdtDecodeStatus decode_rdt_record(const std::uint8_t* data, std::size_t size,
                                  RdtRecord& out) noexcept;

}  // namespace hfvc::ati
