#include "hfvc/ati/rdt_codec.hpp"

#include "big_endian.hpp"

namespace hfvc::ati {

using detail::load_be16;
using detail::load_be32;
using detail::store_be16;
using detail::store_be32;

void encode_rdt_request(const RdtRequest& request,
                        std::array<std::uint8_t, kRdtRequestSize>& out) noexcept {
  store_be16(request.header, &out[0]);
  store_be16(static_cast<std::uint16_t>(request.command), &out[2]);
  store_be32(request.sample_count, &out[4]);
}

RdtDecodeStatus decode_rdt_request(const std::uint8_t* data, std::size_t size,
                                   RdtRequest& out) noexcept {
  if (data == nullptr || size != kRdtRequestSize) return RdtDecodeStatus::kWrongSize;
  out.header = load_be16(&data[0]);
  if (out.header != kRdtCommandHeader) return RdtDecodeStatus::kBadHeader;
  out.command = static_cast<RdtCommand>(load_be16(&data[2]));
  out.sample_count = load_be32(&data[4]);
  return RdtDecodeStatus::kOk;
}

void encode_rdt_record(const RdtRecord& record,
                       std::array<std::uint8_t, kRdtRecordSize>& out) noexcept {
  store_be32(record.rdt_sequence, &out[0]);
  store_be32(record.ft_sequence, &out[4]);
  store_be32(record.status, &out[8]);
  for (int i = 0; i < 6; ++i) {
    store_be32(static_cast<std::uint32_t>(record.counts[i]), &out[12 + 4 * i]);
  }
}

RdtDecodeStatus decode_rdt_record(const std::uint8_t* data, std::size_t size,
                                  RdtRecord& out) noexcept {
  if (data == nullptr || size != kRdtRecordSize) return RdtDecodeStatus::kWrongSize;
  out.rdt_sequence = load_be32(&data[0]);
  out.ft_sequence = load_be32(&data[4]);
  out.status = load_be32(&data[8]);
  for (int i = 0; i < 6; ++i)
    out.counts[i] = static_cast<std::int32_t>(load_be32(&data[12 + 4 * i]));
  return RdtDecodeStatus::kOk;
}

}  // namespace hfvc::ati
