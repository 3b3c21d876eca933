// libFuzzer target: Linux can_frame decoding and the NETCANOEM reply decoders/reassemblers on
// an arbitrary stream of 16-byte datagrams (docs/sensors.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "hfvc/ati/can_frame.hpp"
#include "hfvc/ati/netcanoem_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hfvc::ati;
  GaugeReplyAssembler gauges(kNetCanDefaultBaseId);
  CalibrationRowAssembler row(kNetCanDefaultBaseId);
  const CalibrationMatrix C = CalibrationMatrix::Identity() * 1000.0;
  const CountsPerUnit counts;
  for (std::size_t at = 0; at < size; at += kLinuxCanFrameSize) {
    const std::size_t chunk = size - at < kLinuxCanFrameSize ? size - at : kLinuxCanFrameSize;
    CanFrame frame;
    if (decode_linux_can_frame(data + at, chunk, frame) != CanDecodeStatus::kOk) continue;
    if (frame.dlc > 8) std::abort();
    if (gauges.feed(frame) == NetCanDecodeStatus::kComplete) {
      const auto w = gauges_to_wrench(C, gauges.gauges(), Gauges{}, counts);
      if (!w.allFinite()) std::abort();
      gauges.reset();
    }
    if (row.feed(frame) == NetCanDecodeStatus::kComplete) row.reset();
    CountsPerUnit cpu;
    decode_counts_per_unit(frame, kNetCanDefaultBaseId, cpu);
    std::uint8_t index = 0;
    decode_calibration_echo(frame, kNetCanDefaultBaseId, index);
  }
  return 0;
}
