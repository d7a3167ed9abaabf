// The laser driver's SCIP session against an in-process fake URG (core::scip::Responder
// behind a fault-injecting ByteLink): baud detection and SS, SCIP 1.1 switch, a
// stream left running, streaming with rejections, and the give-up conditions
// that trigger a reconnect. The state
// machine is core::scip::Session (tested alone in tests/core/scip); these
// tests prove the host's layer: ByteLink rates, reads, error texts, stamps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "components/laser/scip_session.hpp"
#include "tests/components/laser/fake_urg.hpp"

namespace pasillo {
namespace {

using core::scip::SessionConfig;
using laser::ScanSample;
using laser::ScipSession;

bool received(const test::FakeUrg& urg, const std::string& line) {
  return std::find(urg.received.begin(), urg.received.end(), line) != urg.received.end();
}

std::vector<std::vector<float>> collect(ScipSession& s, int polls, bool* ok) {
  std::vector<std::vector<float>> scans;
  std::string error;
  *ok = true;
  for (int i = 0; i < polls && *ok; ++i) {
    *ok = s.poll(
        10,
        [&](const ScanSample& sample) {
          scans.emplace_back(sample.range_m, sample.range_m + sample.count);
        },
        &error);
  }
  return scans;
}

TEST(ScipSession, DetectsTheBaudRateAndSwitchesWithSs) {
  test::FakeUrg urg;
  urg.sensor_baud = 19200;
  SessionConfig config;
  config.baud = 115200;
  ScipSession session(urg, config);
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  EXPECT_TRUE(received(urg, "SS115200"));
  EXPECT_EQ(urg.sensor_baud, 115200u);
  EXPECT_EQ(urg.host_baud(), 115200u);
  EXPECT_EQ(session.stats().baud, 115200u);
  EXPECT_EQ(session.angle_model().afrt, 384u);
  EXPECT_EQ(session.angle_model().ares, 1024u);
  EXPECT_STREQ(session.identity().vendor, "Hokuyo Automatic Co.,Ltd.");
  EXPECT_STREQ(session.identity().product, "SOKUIKI Sensor URG-04LX");
  EXPECT_STREQ(session.identity().serial, "F0000001");
}

TEST(ScipSession, AlreadyAtTheRateSendsNoSs) {
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  ScipSession session(urg, SessionConfig{});
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  EXPECT_FALSE(received(urg, "SS115200"));
}

TEST(ScipSession, SwitchesAScip11SensorTo20) {
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  urg.scip11 = true;
  ScipSession session(urg, SessionConfig{});
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  EXPECT_FALSE(urg.scip11);
  EXPECT_TRUE(received(urg, "SCIP2.0"));
}

TEST(ScipSession, StopsAStreamLeftRunningBeforeTalking) {
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  urg.leave_stream_running();
  ScipSession session(urg, SessionConfig{});
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  EXPECT_EQ(urg.received.front(), "QT");
  EXPECT_FALSE(urg.streaming);
}

TEST(ScipSession, StreamsScansAndCountsRejections) {
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  for (std::size_t i = 0; i < urg.values.size(); ++i) {
    urg.values[i] = static_cast<uint32_t>(100 + i);
  }
  urg.values[0] = 0;  // no return
  urg.values[1] = 7;  // error code
  ScipSession session(urg, SessionConfig{});
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  ASSERT_TRUE(session.start_streaming(&error)) << error;
  EXPECT_TRUE(received(urg, "MS0044072500000"));
  bool ok = false;
  std::vector<std::vector<float>> scans = collect(session, 3, &ok);
  ASSERT_TRUE(ok);
  ASSERT_EQ(scans.size(), 3u);
  ASSERT_EQ(scans[0].size(), 682u);
  EXPECT_TRUE(std::isinf(scans[0][0]));
  EXPECT_TRUE(std::isnan(scans[0][1]));
  EXPECT_FLOAT_EQ(scans[0][681], 0.781f);
  urg.corrupt_next = true;
  scans = collect(session, 3, &ok);
  ASSERT_TRUE(ok);
  EXPECT_EQ(scans.size(), 2u);  // the corrupted one is rejected, the next ones arrive
  EXPECT_EQ(session.stats().frames_rejected, 1u);
  EXPECT_EQ(session.stats().frames_good, 5u);
  ASSERT_TRUE(session.stop_streaming(&error)) << error;
  EXPECT_FALSE(urg.streaming);
}

TEST(ScipSession, StampsFollowTheSensorClock) {
  // Host receipt times jitter by up to 30 ms; the stamps keep the sensor's
  // 100 ms spacing once the least-delayed frame has set the offset.
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  double host = 5000.0;
  ScipSession session(urg, SessionConfig{}, [&host] { return host += 1e-6; });
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  ASSERT_TRUE(session.start_streaming(&error)) << error;
  const double jitter_s[] = {0.030, 0.000, 0.012, 0.025, 0.004, 0.018, 0.009};
  std::vector<double> stamps;
  for (double jitter : jitter_s) {
    const double before = host;
    host = before + 0.100 + jitter;
    ASSERT_TRUE(session.poll(
        10, [&](const ScanSample& s) { stamps.push_back(s.stamp_s); }, &error));
    host = before + 0.100;
  }
  ASSERT_EQ(stamps.size(), 7u);
  for (std::size_t i = 2; i < stamps.size(); ++i) {
    EXPECT_NEAR(stamps[i] - stamps[i - 1], 0.100, 1e-3) << i;
  }
}

TEST(ScipSession, GivesUpAfterConsecutiveRejections) {
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  SessionConfig config;
  config.max_consecutive_errors = 3;
  ScipSession session(urg, config);
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  ASSERT_TRUE(session.start_streaming(&error)) << error;
  bool ok = true;
  for (int i = 0; i < 10 && ok; ++i) {
    urg.corrupt_next = true;
    ok = session.poll(
        10, [](const ScanSample&) {}, &error);
  }
  EXPECT_FALSE(ok);
  EXPECT_NE(error.find("3 frames in a row rejected"), std::string::npos) << error;
}

TEST(ScipSession, DeviceLossAndSilenceEndThePoll) {
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  ScipSession session(urg, SessionConfig{});
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  ASSERT_TRUE(session.start_streaming(&error)) << error;
  urg.lost = true;
  EXPECT_FALSE(session.poll(
      10, [](const ScanSample&) {}, &error));
  EXPECT_NE(error.find("device lost"), std::string::npos);

  test::FakeUrg quiet;
  quiet.sensor_baud = 115200;
  SessionConfig config;
  config.scan_timeout_ms = 100;
  ScipSession silent(quiet, config);
  ASSERT_TRUE(silent.connect(&error)) << error;
  ASSERT_TRUE(silent.start_streaming(&error)) << error;
  quiet.streaming = false;  // the sensor stops sending
  bool ok = true;
  for (int i = 0; i < 100 && ok; ++i)
    ok = silent.poll(
        10, [](const ScanSample&) {}, &error);
  EXPECT_FALSE(ok);
  EXPECT_NE(error.find("no scan for 100 ms"), std::string::npos) << error;
}

TEST(ScipSession, ALostReplyIsAskedForAgain) {
  test::FakeUrg urg;
  urg.sensor_baud = 115200;
  urg.drop_replies = 2;  // the first VV and its first retry vanish
  SessionConfig config;
  config.reply_timeout_ms = 50;
  ScipSession session(urg, config);
  std::string error;
  ASSERT_TRUE(session.connect(&error)) << error;
  EXPECT_EQ(std::count(urg.received.begin(), urg.received.end(), "VV"), 3);  // the 3rd is answered
  EXPECT_EQ(session.core().stats().retries, 2u);

  test::FakeUrg deaf;
  deaf.sensor_baud = 115200;
  deaf.drop_replies = 100;
  ScipSession give_up(deaf, config);
  EXPECT_FALSE(give_up.connect(&error));
  EXPECT_NE(error.find("no reply to VV within 50 ms (3 attempts)"), std::string::npos) << error;
}

TEST(ScipSession, NoSensorAtAnyRate) {
  test::FakeUrg urg;
  urg.sensor_baud = 9600;  // not a rate the URG family uses
  SessionConfig config;
  config.reply_timeout_ms = 30;
  ScipSession session(urg, config);
  std::string error;
  EXPECT_FALSE(session.connect(&error));
  EXPECT_EQ(error, "no SCIP reply at any baud rate");
}

}  // namespace
}  // namespace pasillo
