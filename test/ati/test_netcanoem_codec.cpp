#include <gtest/gtest.h>

#include "hfvc/ati/netcanoem_codec.hpp"
#include "hfvc/ati/wrench_sample.hpp"

namespace hfvc::ati {
namespace {

CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), f.data.begin());
  return f;
}

TEST(NetCanCodec, IdentifiersAreBaseShiftedFourOrOpcode) {
  EXPECT_EQ(netcan_id(0x20, NetCanOpcode::kReadGauges), 0x200u);
  EXPECT_EQ(netcan_id(0x20, NetCanOpcode::kReadFirmwareVersion), 0x20Fu);
  EXPECT_EQ(netcan_id(0x7F, NetCanOpcode::kReadCountsPerUnit), 0x7F7u);
  const CanFrame read = make_netcan_request(0x20, NetCanOpcode::kReadGauges);
  EXPECT_EQ(read.id, 0x200u);
  EXPECT_EQ(read.dlc, 0);
  const CanFrame row = make_netcan_request(0x20, NetCanOpcode::kReadCalibrationRow, 1, 5);
  EXPECT_EQ(row.id, 0x202u);
  EXPECT_EQ(row.dlc, 1);
  EXPECT_EQ(row.data[0], 5);
}

TEST(NetCanCodec, GaugeReplyIsReassembledAndReorderedInEitherOrder) {
  // op 0x0: status 0x8000, sg0 = 100, sg2 = -100, sg4 = 32767; op 0x1: sg1 = 1, sg3 = 2, sg5 = -1.
  const CanFrame first = frame(0x200, {0x80, 0x00, 0x00, 0x64, 0xFF, 0x9C, 0x7F, 0xFF});
  const CanFrame second = frame(0x201, {0x00, 0x01, 0x00, 0x02, 0xFF, 0xFF});
  const Gauges expected{100, 1, -100, 2, 32767, -1};
  for (bool reversed : {false, true}) {
    GaugeReplyAssembler a(0x20);
    EXPECT_EQ(a.feed(reversed ? second : first), NetCanDecodeStatus::kPending);
    EXPECT_EQ(a.feed(reversed ? first : second), NetCanDecodeStatus::kComplete);
    EXPECT_EQ(a.status(), 0x8000);
    EXPECT_EQ(a.gauges(), expected);
    EXPECT_TRUE(gauges_saturated(a.gauges()));
  }
}

TEST(NetCanCodec, GaugeFramesOfWrongLengthOrOtherNodesAreRejected) {
  GaugeReplyAssembler a(0x20);
  EXPECT_EQ(a.feed(frame(0x200, {0, 0, 0, 0, 0, 0})), NetCanDecodeStatus::kBadLength);
  EXPECT_EQ(a.feed(frame(0x201, {0, 0, 0, 0, 0, 0, 0, 0})), NetCanDecodeStatus::kBadLength);
  EXPECT_EQ(a.feed(frame(0x210, {0, 0, 0, 0, 0, 0, 0, 0})), NetCanDecodeStatus::kForeign);
  EXPECT_EQ(a.feed(frame(0x207, {0, 0, 0, 0, 0, 0, 0, 0})), NetCanDecodeStatus::kForeign);
  EXPECT_EQ(a.feed(frame(0x200 | kCanEffFlag, {0, 0, 0, 0, 0, 0, 0, 0})),
            NetCanDecodeStatus::kForeign);
  EXPECT_EQ(a.feed(frame(0x200 | kCanRtrFlag, {})), NetCanDecodeStatus::kForeign);
}

TEST(NetCanCodec, CalibrationRowIsSixBigEndianFloatsOverThreeFrames) {
  CalibrationRowAssembler rows(0x20);
  EXPECT_EQ(rows.feed(frame(0x204, {0xbf, 0x00, 0x00, 0x00, 0x40, 0x40, 0x00, 0x00})),
            NetCanDecodeStatus::kPending);
  EXPECT_EQ(rows.feed(frame(0x202, {0x3f, 0xc0, 0x00, 0x00, 0xc0, 0x10, 0x00, 0x00})),
            NetCanDecodeStatus::kPending);
  EXPECT_EQ(rows.feed(frame(0x203, {0x44, 0x7a, 0x00, 0x00, 0x3e, 0x00, 0x00, 0x00})),
            NetCanDecodeStatus::kComplete);
  const std::array<float, 6> expected{1.5F, -2.25F, 1000.0F, 0.125F, -0.5F, 3.0F};
  EXPECT_EQ(rows.row(), expected);
}

TEST(NetCanCodec, CountsPerUnitAndCalibrationEcho) {
  CountsPerUnit counts;
  ASSERT_EQ(decode_counts_per_unit(frame(0x207, {0x00, 0x0F, 0x42, 0x40, 0x00, 0x00, 0x03, 0xE8}),
                                   0x20, counts),
            NetCanDecodeStatus::kComplete);
  EXPECT_EQ(counts.counts_per_force, 1'000'000.0);
  EXPECT_EQ(counts.counts_per_torque, 1000.0);
  EXPECT_EQ(decode_counts_per_unit(frame(0x207, {0, 0, 0, 1}), 0x20, counts),
            NetCanDecodeStatus::kBadLength);
  std::uint8_t index = 0xFF;
  EXPECT_EQ(decode_calibration_echo(frame(0x206, {3}), 0x20, index), NetCanDecodeStatus::kComplete);
  EXPECT_EQ(index, 3);
  EXPECT_EQ(decode_calibration_echo(frame(0x216, {3}), 0x20, index), NetCanDecodeStatus::kForeign);
}

TEST(NetCanCodec, ConversionAppliesMatrixBiasAndCountsPerUnit) {
  CalibrationMatrix C = CalibrationMatrix::Identity() * 1000.0;
  C(0, 1) = 500.0;  // Fx also sees gauge 1
  const Gauges gauges{100, 20, -30, 40, 50, -60};
  const Gauges bias{0, 10, 0, 0, 0, 0};
  const CountsPerUnit counts{1'000'000.0, 10'000.0};
  const Vector6d w = gauges_to_wrench(C, gauges, bias, counts);
  EXPECT_DOUBLE_EQ(w[0], (1000.0 * 100 + 500.0 * 10) / 1e6);
  EXPECT_DOUBLE_EQ(w[1], 1000.0 * 10 / 1e6);
  EXPECT_DOUBLE_EQ(w[2], -30'000.0 / 1e6);
  EXPECT_DOUBLE_EQ(w[3], 40'000.0 / 1e4);
  EXPECT_DOUBLE_EQ(w[5], -60'000.0 / 1e4);
  EXPECT_FALSE(gauges_saturated(gauges));
  EXPECT_TRUE(gauges_saturated(Gauges{0, 0, 0, -32768, 0, 0}));
}

TEST(NetCanCodec, StatusMasksMatchTheManual) {
  EXPECT_EQ(kNetCanAnyError, 0x8000);
  EXPECT_EQ(kNetCanCriticalMask, 0x18FE);  // bits 1-7, 11, 12
  EXPECT_EQ(
      kNetCanCriticalMask & (kNetCanWatchdogReset | kNetCanConfigurationInvalid | kNetCanBusError),
      0);
}

TEST(LinuxCanFrame, LayoutIsIdLittleEndianDlcPadData) {
  CanFrame f;
  f.id = 0x201;
  f.dlc = 6;
  f.data = {1, 2, 3, 4, 5, 6, 0xAA, 0xBB};  // bytes past dlc are not sent
  std::array<std::uint8_t, kLinuxCanFrameSize> bytes{};
  encode_linux_can_frame(f, bytes);
  const std::array<std::uint8_t, 16> expected{0x01, 0x02, 0, 0, 6, 0, 0, 0, 1, 2, 3, 4, 5, 6, 0, 0};
  EXPECT_EQ(bytes, expected);
  CanFrame back;
  ASSERT_EQ(decode_linux_can_frame(bytes.data(), bytes.size(), back), CanDecodeStatus::kOk);
  EXPECT_EQ(back.id, 0x201u);
  EXPECT_EQ(back.dlc, 6);
  EXPECT_EQ(back.data[5], 6);
  EXPECT_EQ(back.data[6], 0);
}

TEST(LinuxCanFrame, BadSizeOrDlcIsRejected) {
  std::array<std::uint8_t, 17> bytes{};
  CanFrame f;
  EXPECT_EQ(decode_linux_can_frame(bytes.data(), 15, f), CanDecodeStatus::kWrongSize);
  EXPECT_EQ(decode_linux_can_frame(bytes.data(), 17, f), CanDecodeStatus::kWrongSize);
  bytes[4] = 9;
  EXPECT_EQ(decode_linux_can_frame(bytes.data(), 16, f), CanDecodeStatus::kBadDlc);
}

}  // namespace
}  // namespace hfvc::ati
