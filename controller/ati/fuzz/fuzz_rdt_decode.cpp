// libFuzzer target: RDT request and record decoders on arbitrary datagrams (docs/sensors.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "hfvc/ati/rdt_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hfvc::ati;
  RdtRecord record;
  if (decode_rdt_record(data, size, record) == RdtDecodeStatus::kOk) {
    std::array<std::uint8_t, kRdtRecordSize> again{};
    encode_rdt_record(record, again);
    for (std::size_t i = 0; i < kRdtRecordSize; ++i) {
      if (again[i] != data[i]) std::abort();  // decode/encode must round-trip exactly
    }
  } else if (size == kRdtRecordSize) {
    std::abort();
  }
  RdtRequest request;
  if (decode_rdt_request(data, size, request) == RdtDecodeStatus::kOk) {
    std::array<std::uint8_t, kRdtRequestSize> again{};
    encode_rdt_request(request, again);
    for (std::size_t i = 0; i < kRdtRequestSize; ++i) {
      if (again[i] != data[i]) std::abort();
    }
  }
  return 0;
}
