#include <gtest/gtest.h>

#include <vector>

#include "hfvc/ati/rdt_codec.hpp"

namespace hfvc::ati {
namespace {

TEST(RdtCodec, StartRequestIsTheDocumentedEightBytes) {
  std::array<std::uint8_t, kRdtRequestSize> bytes{};
  encode_rdt_request(RdtRequest{kRdtCommandHeader, RdtCommand::kStartRealTime, 0}, bytes);
  const std::array<std::uint8_t, 8> expected{0x12, 0x34, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(bytes, expected);
}

TEST(RdtCodec, SampleCountIsAFullBigEndianUint32) {
  // The authors' packer repeats the low 16 bits; ours must not.
  std::array<std::uint8_t, kRdtRequestSize> bytes{};
  encode_rdt_request(RdtRequest{kRdtCommandHeader, RdtCommand::kSetSoftwareBias, 0x01020304},
                     bytes);
  const std::array<std::uint8_t, 8> expected{0x12, 0x34, 0x00, 0x42, 0x01, 0x02, 0x03, 0x04};
  EXPECT_EQ(bytes, expected);
  RdtRequest back;
  ASSERT_EQ(decode_rdt_request(bytes.data(), bytes.size(), back), RdtDecodeStatus::kOk);
  EXPECT_EQ(back.command, RdtCommand::kSetSoftwareBias);
  EXPECT_EQ(back.sample_count, 0x01020304u);
}

TEST(RdtCodec, RequestWithWrongHeaderOrSizeIsRejected) {
  const std::uint8_t bad_header[8] = {0x43, 0x21, 0, 2, 0, 0, 0, 0};
  RdtRequest r;
  EXPECT_EQ(decode_rdt_request(bad_header, 8, r), RdtDecodeStatus::kBadHeader);
  EXPECT_EQ(decode_rdt_request(bad_header, 7, r), RdtDecodeStatus::kWrongSize);
}

TEST(RdtCodec, DecodesAKnownRecord) {
  // rdt_sequence 5, ft_sequence 10, status 0x80000001,
  // Fx 1000000, Fy -2500000, Fz 0, Tx 1, Ty -1, Tz 0x7FFFFFFF.
  const std::vector<std::uint8_t> bytes{0x00, 0x00, 0x00, 0x05, 0x00, 0x00, 0x00, 0x0A, 0x80,
                                        0x00, 0x00, 0x01, 0x00, 0x0F, 0x42, 0x40, 0xFF, 0xD9,
                                        0xDA, 0x60, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                                        0x01, 0xFF, 0xFF, 0xFF, 0xFF, 0x7F, 0xFF, 0xFF, 0xFF};
  RdtRecord r;
  ASSERT_EQ(decode_rdt_record(bytes.data(), bytes.size(), r), RdtDecodeStatus::kOk);
  EXPECT_EQ(r.rdt_sequence, 5u);
  EXPECT_EQ(r.ft_sequence, 10u);
  EXPECT_EQ(r.status, 0x80000001u);
  const std::array<std::int32_t, 6> counts{1000000, -2500000, 0, 1, -1, 0x7FFFFFFF};
  EXPECT_EQ(r.counts, counts);

  std::array<std::uint8_t, kRdtRecordSize> again{};
  encode_rdt_record(r, again);
  EXPECT_EQ(std::vector<std::uint8_t>(again.begin(), again.end()), bytes);
}

TEST(RdtCodec, RecordOfAnyOtherSizeIsRejected) {
  const std::vector<std::uint8_t> bytes(72, 0);
  RdtRecord r;
  EXPECT_EQ(decode_rdt_record(bytes.data(), 35, r), RdtDecodeStatus::kWrongSize);
  EXPECT_EQ(decode_rdt_record(bytes.data(), 37, r), RdtDecodeStatus::kWrongSize);
  EXPECT_EQ(decode_rdt_record(bytes.data(), 72, r), RdtDecodeStatus::kWrongSize);
  EXPECT_EQ(decode_rdt_record(nullptr, 36, r), RdtDecodeStatus::kWrongSize);
}

}  // namespace
}  // namespace hfvc::ati
