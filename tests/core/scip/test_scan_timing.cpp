// Scan frame wire time and arrival period: hand-computed figures and the
// byte count of frames the encoder really writes.
#include <gtest/gtest.h>

#include <vector>

#include "core/scip/reply_encoder.hpp"
#include "core/scip/scan_timing.hpp"

namespace scip = pasillo::core::scip;
using pasillo::core::Status;
using scip::CommandId;

namespace {

scip::Command ms_full() {
  return scip::make_scan_command(CommandId::kMs, 44, 725, 0, 0, 0, nullptr);
}

}  // namespace

TEST(ScipScanTiming, WireTimeRoundsUp) {
  EXPECT_EQ(scip::wire_time_us(1, 115200), 87u);  // 86.8 us
  EXPECT_EQ(scip::wire_time_us(11520, 115200), 1000000u);
  EXPECT_EQ(scip::wire_time_us(0, 115200), 0u);
  EXPECT_EQ(scip::wire_time_us(10, 0), 0u);
  EXPECT_EQ(scip::motor_period_us(scip::kUrg04lxModel), 100000u);  // SCAN 600 rpm
}

TEST(ScipScanTiming, TheThesisFrameIsLineBoundAt115200) {
  // MS0044072500000: echo 16 + status 4 + time stamp 6 + 1364 data characters in 22 lines
  // (+ sum and LF each) + final LF = 1435 bytes; 14350 bits at 115200 bit/s = 124.566 ms.
  scip::ScanTiming t{};
  ASSERT_EQ(scip::scan_timing(ms_full(), 682, 115200, scip::kUrg04lxModel, &t), Status::kOk);
  EXPECT_EQ(t.frame_bytes, 1435u);
  EXPECT_EQ(t.wire_us, 124566u);
  EXPECT_EQ(t.motor_us, 100000u);
  EXPECT_TRUE(t.line_bound);
  EXPECT_EQ(t.period_us, 124566u);
  // The URG-04LX's power-on rate: one scan every 0.75 s.
  ASSERT_EQ(scip::scan_timing(ms_full(), 682, 19200, scip::kUrg04lxModel, &t), Status::kOk);
  EXPECT_EQ(t.period_us, 747396u);
  // Fast enough a line: the motor sets the period.
  ASSERT_EQ(scip::scan_timing(ms_full(), 682, 750000, scip::kUrg04lxModel, &t), Status::kOk);
  EXPECT_FALSE(t.line_bound);
  EXPECT_EQ(t.period_us, 100000u);
}

TEST(ScipScanTiming, FrameBytesAreWhatTheEncoderWrites) {
  const scip::Command cmds[] = {ms_full(),
                                scip::make_scan_command(CommandId::kMd, 44, 725, 0, 0, 0, nullptr),
                                scip::make_scan_command(CommandId::kMs, 0, 768, 3, 0, 0, nullptr)};
  for (const scip::Command& c : cmds) {
    const size_t n = scip::expected_readings(c);
    std::vector<uint32_t> values(n, 1234u);
    std::vector<uint8_t> out(8192);
    size_t length = 0;
    ASSERT_EQ(scip::encode_scan_reply(c, 42u, values.data(), n, out.data(), out.size(), &length),
              Status::kOk);
    scip::ScanTiming t{};
    ASSERT_EQ(scip::scan_timing(c, n, 115200, scip::kUrg04lxModel, &t), Status::kOk);
    EXPECT_EQ(t.frame_bytes, length);
  }
}

TEST(ScipScanTiming, BadInputIsRefused) {
  scip::ScanTiming t{};
  const scip::Command gs = scip::make_command(CommandId::kGs);
  EXPECT_EQ(scip::scan_timing(gs, 682, 115200, scip::kUrg04lxModel, &t), Status::kInvalidArgument);
  EXPECT_EQ(scip::scan_timing(ms_full(), 0, 115200, scip::kUrg04lxModel, &t),
            Status::kInvalidArgument);
  EXPECT_EQ(scip::scan_timing(ms_full(), 682, 0, scip::kUrg04lxModel, &t),
            Status::kInvalidArgument);
  scip::AngleModel stopped = scip::kUrg04lxModel;
  stopped.scan_rpm = 0;
  EXPECT_EQ(scip::scan_timing(ms_full(), 682, 115200, stopped, &t), Status::kInvalidArgument);
  EXPECT_EQ(scip::scan_timing(ms_full(), 682, 115200, scip::kUrg04lxModel, nullptr),
            Status::kInvalidArgument);
}
