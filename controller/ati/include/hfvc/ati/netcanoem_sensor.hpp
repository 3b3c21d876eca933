/// @file
/// @brief ATI NETCANOEM driver: one gauge request per sample over a CanTransport, polled as
/// fast as the bus allows (up to a rate cap), with the calibration read from the sensor at start.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "hfvc/ati/can_transport.hpp"
#include "hfvc/ati/force_sensor.hpp"
#include "hfvc/ati/netcanoem_codec.hpp"

namespace hfvc::ati {

/// Settings of NetCanOemSensor. Units: s, Hz.
struct NetCanOemSettings {
  std::uint8_t base_id = kNetCanDefaultBaseId;  ///< 7-bit node base ID
  std::uint8_t calibration_index = 0;           ///< active calibration slot, 0..15
  /// Counts per unit to use instead of the sensor's own (opcode 0x7); 0 keeps the sensor's.
  double counts_per_force_override = 0.0;
  double counts_per_torque_override = 0.0;
  double setup_timeout_s = 0.1;      ///< wait per set-up reply (TRI's driver uses 100 ms)
  int setup_attempts = 3;            ///< tries of each set-up request before start() fails
  double response_timeout_s = 0.01;  ///< wait for a gauge reply; expiry counts one lost sample
  /// Upper bound on the polling rate; 0 polls back to back. 1 kHz needs a bus of >= 500 kbit/s:
  /// below that the driver runs as fast as the bus allows (see SensorStats::rate_hz).
  double max_rate_hz = 1000.0;
  SampleCheckSettings checks;

  /// @throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Mini-40 over CAN. start() sets the active calibration (and checks the echo), reads the 6x6
/// calibration matrix and the counts per unit, then starts the polling thread: request (DLC 0),
/// two reply frames reassembled in either order, status and saturation decoded, converted and
/// published. sample.sequence counts requests, so a lost reply shows as a jump.
class NetCanOemSensor final : public ForceSensor {
 public:
  /// @throws std::invalid_argument if @p transport is null or @p settings is invalid.
  NetCanOemSensor(std::unique_ptr<CanTransport> transport, const NetCanOemSettings& settings);
  ~NetCanOemSensor() override;

  /// @throws std::runtime_error naming the step (and the transport) when the sensor does not
  /// answer or answers wrongly.
  void start() override;
  void stop() noexcept override;

  /// Host-side bias (there is none in the sensor over CAN): the next complete gauge reading
  /// becomes the bias subtracted from all later ones. Any thread.
  void request_bias() noexcept { bias_requested_.store(true, std::memory_order_relaxed); }

  /// Read from the sensor by start() (rows Fx..Tz, columns sg0..sg5).
  const CalibrationMatrix& calibration() const noexcept { return calibration_; }
  /// In use after start(): the sensor's, or the overrides.
  const CountsPerUnit& counts() const noexcept { return counts_; }
  /// What the sensor itself reported (opcode 0x7), before any override.
  const CountsPerUnit& sensor_counts() const noexcept { return sensor_counts_; }

 private:
  /// Sends @p request and feeds replies to @p accept until it returns kComplete, retrying.
  template <typename Accept>
  void transact(const CanFrame& request, const char* what, Accept&& accept);
  void run() noexcept;
  void poll_once(std::uint32_t sequence) noexcept;
  void drain() noexcept;

  std::unique_ptr<CanTransport> transport_;
  NetCanOemSettings settings_;
  CalibrationMatrix calibration_ = CalibrationMatrix::Zero();
  CountsPerUnit counts_;
  CountsPerUnit sensor_counts_;
  Gauges bias_{};
  GaugeReplyAssembler assembler_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> bias_requested_{false};
};

}  // namespace hfvc::ati
