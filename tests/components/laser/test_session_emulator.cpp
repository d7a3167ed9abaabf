// The laser driver's SCIP session against the real pasillo-urg-emulator
// process on a pty: every decoded scan equals the log's, corrupted frames are
// counted without losing the good ones, a hang-up ends the session.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/laser/scip_session.hpp"
#include "components/laser/serial_link.hpp"
#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace {

const std::string kLog = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

// The log's raw values as the emulator sends them: codes 1..19 become 1.
std::vector<std::vector<uint32_t>> log_values() {
  std::vector<std::vector<uint32_t>> scans;
  std::ifstream in(kLog);
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::vector<std::string> t;
    for (std::string tok; s >> tok;) t.push_back(tok);
    std::vector<uint32_t> v;
    for (std::size_t i = 24; i < 24 + 682 && i < t.size(); ++i) {
      const auto r = static_cast<uint32_t>(std::stoul(t[i]));
      v.push_back(r >= 1 && r < 20 ? 1u : r);
    }
    scans.push_back(v);
  }
  return scans;
}

struct Emulator {
  std::string link;
  std::unique_ptr<kit::ChildProcess> process;

  explicit Emulator(std::vector<std::string> extra = {}) {
    link =
        ::testing::TempDir() + "urg-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
    std::vector<std::string> argv = {PASILLO_URG_EMULATOR, "--log", kLog, "--pty-link", link};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process = std::make_unique<kit::ChildProcess>(argv);
    for (int i = 0; i < 500 && ::access(link.c_str(), F_OK) != 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  static int counter;
};
int Emulator::counter = 0;

struct Decoded {
  uint64_t sensor_ms;
  std::vector<uint32_t> raw;
};

std::vector<Decoded> stream(laser::ScipSession& session, std::size_t frames, bool* ok,
                            std::string* error) {
  std::vector<Decoded> out;
  *ok = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (*ok && out.size() < frames && std::chrono::steady_clock::now() < deadline) {
    *ok = session.poll(
        50,
        [&](const laser::ScanSample& s) {
          out.push_back(Decoded{s.sensor_time_ms, std::vector<uint32_t>(s.raw, s.raw + s.count)});
        },
        error);
  }
  return out;
}

TEST(SessionWithEmulator, EveryScanEqualsTheLog) {
  Emulator emu;
  laser::SerialLink link;
  std::string error;
  ASSERT_TRUE(link.open(emu.link, 19200, &error)) << error;
  core::scip::SessionConfig config;
  config.three_char = true;  // MD: values above 4095 mm arrive intact
  laser::ScipSession session(link, config);
  ASSERT_TRUE(session.connect(&error)) << error;
  EXPECT_EQ(session.angle_model().amin, 44u);
  EXPECT_EQ(session.angle_model().amax, 725u);
  ASSERT_TRUE(session.start_streaming(&error)) << error;
  bool ok = false;
  const std::vector<Decoded> got = stream(session, 8, &ok, &error);
  ASSERT_TRUE(ok) << error;
  ASSERT_EQ(got.size(), 8u);
  const auto want = log_values();
  for (std::size_t k = 0; k < got.size(); ++k) {
    ASSERT_EQ(got[k].raw.size(), 682u);
    EXPECT_EQ(got[k].raw, want[k]) << "scan " << k;
    if (k > 0) {
      EXPECT_GT(got[k].sensor_ms, got[k - 1].sensor_ms);
    }
  }
  EXPECT_EQ(session.stats().frames_rejected, 0u);
  ASSERT_TRUE(session.stop_streaming(&error)) << error;
  EXPECT_EQ(emu.process->terminate(), 0);
}

TEST(SessionWithEmulator, CorruptedFramesAndGarbageAreCountedAndNoGoodFrameIsLost) {
  Emulator emu({"--corrupt-rate", "0.3", "--garbage-rate", "0.2", "--seed", "7"});
  laser::SerialLink link;
  std::string error;
  ASSERT_TRUE(link.open(emu.link, 19200, &error)) << error;
  core::scip::SessionConfig config;
  config.three_char = true;
  config.max_consecutive_errors = 50;
  laser::ScipSession session(link, config);
  ASSERT_TRUE(session.connect(&error)) << error;
  ASSERT_TRUE(session.start_streaming(&error)) << error;
  bool ok = false;
  const std::vector<Decoded> got = stream(session, 20, &ok, &error);
  ASSERT_TRUE(ok) << error;
  ASSERT_EQ(got.size(), 20u);
  const auto want = log_values();
  // Log scans differ from their neighbours, so each good frame's content says
  // which log scan it is: the indices must increase, and every index skipped
  // must have been counted as a rejection.
  std::size_t previous = 0;
  uint64_t missing = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    std::size_t index = k == 0 ? 0 : previous + 1;
    while (index < previous + 40 && index < want.size() && want[index] != got[k].raw) ++index;
    ASSERT_TRUE(index < want.size() && want[index] == got[k].raw)
        << "good frame " << k << " is not a log scan after " << previous;
    if (k > 0) missing += index - previous - 1;
    previous = index;
  }
  const uint64_t rejected = session.stats().frames_rejected;
  EXPECT_GT(rejected, 0u);
  EXPECT_GE(rejected, missing) << "a scan vanished without being counted";
  EXPECT_EQ(emu.process->terminate(), 0);
}

TEST(SessionWithEmulator, HangUpEndsThePoll) {
  Emulator emu({"--hangup-after-s", "1"});
  laser::SerialLink link;
  std::string error;
  ASSERT_TRUE(link.open(emu.link, 19200, &error)) << error;
  laser::ScipSession session(link, core::scip::SessionConfig{});
  ASSERT_TRUE(session.connect(&error)) << error;
  ASSERT_TRUE(session.start_streaming(&error)) << error;
  bool ok = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (ok && std::chrono::steady_clock::now() < deadline) {
    ok = session.poll(
        50, [](const laser::ScanSample&) {}, &error);
  }
  EXPECT_FALSE(ok);
  EXPECT_FALSE(error.empty());
  EXPECT_GT(session.stats().frames_good, 3u);
  emu.process->wait_exit(5.0);
}

}  // namespace
}  // namespace pasillo
