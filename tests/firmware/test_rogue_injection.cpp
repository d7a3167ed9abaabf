// A rogue radio on the same channel cannot steer the yaw of a firmware that
// signs its link. Real processes: pasillo-xbee-emulator with radios A
// (ground), B (firmware) and R (a promiscuous sniffer and injector, the
// third radio of --rogue-link), pasillo-firmware-host on B with --link-key;
// the test is the genuine ground station on A (signed set-points at 50 Hz
// with the key) and the rogue on R: it sniffs the genuine traffic, then
// injects unsigned, wrongly signed, tampered, tag-flipped, replayed and
// reflected frames, then floods for 1.5 s (bursts of 1000 frames back to
// back). The PWM log must hold exactly the genuine pulses in order (no rogue
// value, no failsafe neutral while the genuine stream runs), and the host's
// per-reason counters must show every kind of rejection.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "components/common/serial/serial_port.hpp"
#include "core/link/crc16.hpp"
#include "core/link/message_signing.hpp"
#include "firmware/app/yaw_pwm.hpp"
#include "host_peer.hpp"
#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace firmware {
namespace {

namespace link = core::link;

constexpr uint64_t kFirmwareRadio = 0x0013A20040000002ull;
const std::string kConfig = std::string(PASILLO_SOURCE_DIR) + "/deploy/config/firmware.yaml";

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "rogue-" + std::to_string(getpid()) + "-" + name;
}

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

uint64_t signing_now() {
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  return link::signing_timestamp_from_unix_us(static_cast<uint64_t>(us));
}

/// The host side of one emulated radio: Transmit Requests out, Receive Packets in.
class RadioHost {
 public:
  bool open(const std::string& path, std::string* error) { return port_.open(path, 115200, error); }
  void send(const std::vector<uint8_t>& rf, uint64_t destination = kFirmwareRadio) {
    link::TransmitRequest r{0, destination, link::kUnknown16, 0, 0, rf.data(), rf.size()};
    uint8_t data[link::kMaxFrameData];
    size_t n = 0;
    ASSERT_EQ(link::encode_transmit_request(r, data, sizeof(data), &n), core::Status::kOk);
    uint8_t out[link::kMaxEncodedFrame];
    size_t out_n = 0;
    ASSERT_EQ(link::encode_frame(data, n, link::ApiMode::kEscaped, out, sizeof(out), &out_n),
              core::Status::kOk);
    std::string error;
    ASSERT_TRUE(port_.write(out, out_n, 2000, &error)) << error;
  }
  /// RF payloads of the Receive Packets read so far.
  std::vector<std::vector<uint8_t>> receive() {
    std::vector<std::vector<uint8_t>> out;
    uint8_t buf[1024];
    std::string error;
    for (;;) {
      const long n = port_.read(buf, sizeof(buf), 0, &error);
      if (n <= 0) break;
      for (long i = 0; i < n; ++i) {
        if (!parser_.feed(buf[i], 0)) continue;
        const uint8_t* rf = nullptr;
        size_t rf_n = 0;
        if (parser_.data()[0] != static_cast<uint8_t>(link::ApiId::kReceivePacket) ||
            link::rf_payload(parser_.data(), parser_.size(), &rf, &rf_n) != core::Status::kOk) {
          continue;
        }
        out.emplace_back(rf, rf + rf_n);
      }
    }
    return out;
  }

 private:
  serial::SerialPort port_;
  link::FrameParser parser_{link::ApiMode::kEscaped};
};

link::SigningConfig signing_config(const uint8_t* key, uint8_t link_id, uint8_t peer) {
  link::SigningConfig c;
  c.enabled = true;
  for (size_t i = 0; i < link::kLinkKeySize; ++i) c.key[i] = key[i];
  c.link_id = link_id;
  c.peer_link_id = peer;
  return c;
}

std::vector<uint8_t> setpoint_bytes(float yaw_rad, uint16_t sequence) {
  link::Message m = test::make_setpoint(yaw_rad, sequence);
  return test::message_bytes(m);
}

std::vector<uint8_t> signed_with(link::LinkSigner& signer, const std::vector<uint8_t>& plain,
                                 uint64_t clock) {
  uint8_t out[link::kMaxRfPayload];
  size_t n = 0;
  EXPECT_EQ(signer.sign(plain.data(), plain.size(), clock, out, sizeof(out), &n),
            core::Status::kOk);
  return std::vector<uint8_t>(out, out + n);
}

void fix_crc(std::vector<uint8_t>* b) {
  const size_t body = b->size() - 2;
  const uint16_t crc = link::crc16(b->data(), body);
  (*b)[body] = static_cast<uint8_t>(crc & 0xFFu);
  (*b)[body + 1] = static_cast<uint8_t>(crc >> 8);
}

/// The genuine ground station on radio A: signed set-points of `yaw` every 20 ms; it checks
/// that what the firmware sends is authentic.
class GenuineStation {
 public:
  GenuineStation(RadioHost* radio, const uint8_t* key)
      : radio_(radio), signer_(signing_config(key, 0, 1)) {}
  void start(float yaw) {
    yaw_.store(yaw);
    thread_ = std::thread([this] { run(); });
  }
  void set_yaw(float yaw) { yaw_.store(yaw); }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  ~GenuineStation() { stop(); }
  uint32_t sent() const { return sent_.load(); }
  uint32_t firmware_authentic() const { return firmware_ok_.load(); }
  uint32_t firmware_rejected() const { return firmware_bad_.load(); }

 private:
  void run() {
    uint16_t sequence = 0;
    while (!stop_.load()) {
      radio_->send(signed_with(signer_, setpoint_bytes(yaw_.load(), sequence++), signing_now()));
      ++sent_;
      for (const auto& rf : radio_->receive()) {
        link::Message m{};
        link::MessageReject why = link::MessageReject::kTooShort;
        if (link::decode_message(rf.data(), rf.size(), &m, &why) == core::Status::kOk &&
            signer_.accept(rf.data(), rf.size(), &why)) {
          ++firmware_ok_;
        } else {
          ++firmware_bad_;
        }
      }
      sleep_ms(20);
    }
  }

  RadioHost* radio_;
  link::LinkSigner signer_;
  std::atomic<float> yaw_{0.0f};
  std::atomic<bool> stop_{false};
  std::atomic<uint32_t> sent_{0};
  std::atomic<uint32_t> firmware_ok_{0};
  std::atomic<uint32_t> firmware_bad_{0};
  std::thread thread_;
};

long first_row_with(const std::string& log, long pulse, std::size_t from) {
  const auto rows = test::read_pwm_log(log);
  for (std::size_t i = from; i < rows.size(); ++i) {
    if (rows[i].pulse_us == pulse) return static_cast<long>(i);
  }
  return -1;
}

long wait_for_pulse(const std::string& log, long pulse, std::size_t from, double timeout_s) {
  long found = -1;
  kit::wait_until(
      [&] {
        found = first_row_with(log, pulse, from);
        return found >= 0;
      },
      timeout_s);
  return found;
}

unsigned long reason_count(const std::string& text, const std::string& reason) {
  const std::regex re("messages rejected by reason: .*\\b" + reason + "=([0-9]+)");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return 0;
  return std::stoul(m[1].str());
}

TEST(RogueInjection, SignedFirmwareFollowsOnlyTheGenuineStation) {
  // The per-vehicle key, as `head -c 32 /dev/urandom | xxd -p -c 64` would write it.
  uint8_t key[link::kLinkKeySize];
  std::random_device entropy;
  for (auto& b : key) b = static_cast<uint8_t>(entropy());
  const std::string key_file = temp_path("link.key");
  {
    std::ofstream out(key_file);
    char hex[3];
    for (uint8_t b : key) {
      std::snprintf(hex, sizeof(hex), "%02x", b);
      out << hex;
    }
    out << "\n";
  }
  ASSERT_EQ(chmod(key_file.c_str(), 0600), 0);

  const std::string a = temp_path("radio-a");
  const std::string b = temp_path("radio-b");
  const std::string r = temp_path("radio-r");
  kit::ChildProcess emulator(
      {PASILLO_XBEE_EMULATOR, "--a-link", a, "--b-link", b, "--rogue-link", r});
  ASSERT_TRUE(kit::wait_until([&] { return ::access(r.c_str(), F_OK) == 0; }, 10.0))
      << emulator.stderr_text();
  const std::string pwm_log = temp_path("pwm.csv");
  kit::ChildProcess firmware({PASILLO_FIRMWARE_HOST, "--link", b, "--pwm-log", pwm_log, "--config",
                              kConfig, "--link-key", key_file});
  ASSERT_GE(wait_for_pulse(pwm_log, 1500, 0, 20.0), 0) << firmware.stderr_text();
  ASSERT_NE(firmware.stdout_text().find("link signing on"), std::string::npos)
      << firmware.stdout_text();

  std::string error;
  RadioHost ground;
  RadioHost rogue;
  ASSERT_TRUE(ground.open(a, &error)) << error;
  ASSERT_TRUE(rogue.open(r, &error)) << error;

  const PwmConfig pwm;
  const long p1 = yaw_to_pulse_us(pwm, 0.3f);
  const long p2 = yaw_to_pulse_us(pwm, -0.3f);
  const long p3 = yaw_to_pulse_us(pwm, 0.1f);
  const long rogue_high = yaw_to_pulse_us(pwm, 0.9f);
  const long rogue_low = yaw_to_pulse_us(pwm, -0.9f);

  // Phase 1: the genuine station holds 0.3 rad; the rogue sniffs.
  GenuineStation station(&ground, key);
  station.start(0.3f);
  const long i1 = wait_for_pulse(pwm_log, p1, 0, 10.0);
  ASSERT_GE(i1, 0) << firmware.stderr_text();
  std::vector<std::vector<uint8_t>> captured_setpoints;
  std::vector<std::vector<uint8_t>> captured_firmware;
  kit::wait_until(
      [&] {
        for (const auto& rf : rogue.receive()) {
          link::Message m{};
          link::MessageReject why = link::MessageReject::kTooShort;
          if (link::decode_message(rf.data(), rf.size(), &m, &why) != core::Status::kOk) continue;
          if (m.type == link::MessageType::kYawSetpoint) {
            captured_setpoints.push_back(rf);
          } else {
            captured_firmware.push_back(rf);
          }
        }
        return captured_setpoints.size() >= 20 && captured_firmware.size() >= 3;
      },
      10.0);
  ASSERT_GE(captured_setpoints.size(), 20u);
  ASSERT_GE(captured_firmware.size(), 3u);

  // Phase 2: the genuine station moves to -0.3 rad; the rogue attacks.
  station.set_yaw(-0.3f);
  const long i2 = wait_for_pulse(pwm_log, p2, static_cast<std::size_t>(i1), 10.0);
  ASSERT_GE(i2, 0);
  uint8_t wrong_key[link::kLinkKeySize];
  for (size_t i = 0; i < link::kLinkKeySize; ++i) wrong_key[i] = static_cast<uint8_t>(key[i] ^ 1u);
  link::LinkSigner forger(signing_config(wrong_key, 0, 1));
  link::LinkSigner foreign(signing_config(wrong_key, 7, 1));
  std::mt19937 rng(5);
  auto unsigned_frame = [&](uint16_t seq) { return setpoint_bytes(seq % 2 ? 0.9f : -0.9f, seq); };
  auto forged_frame = [&](uint16_t seq) {
    return signed_with(forger, setpoint_bytes(0.9f, seq), signing_now() + 100000000u);
  };
  auto foreign_frame = [&](uint16_t seq) {
    return signed_with(foreign, setpoint_bytes(-0.9f, seq), signing_now() + 100000000u);
  };
  auto tampered_frame = [&](size_t k) {
    std::vector<uint8_t> f = captured_setpoints[k % captured_setpoints.size()];
    const std::vector<uint8_t> rogue_payload = setpoint_bytes(0.9f, 0);
    for (size_t i = 6; i < 6 + 4; ++i) f[i] = rogue_payload[i];  // the yaw field
    fix_crc(&f);
    return f;
  };
  auto flipped_frame = [&](size_t k) {
    std::vector<uint8_t> f = captured_setpoints[k % captured_setpoints.size()];
    f[f.size() - 3 - rng() % link::kSignatureTagSize] ^= static_cast<uint8_t>(1u << (rng() % 8));
    fix_crc(&f);
    return f;
  };
  auto replayed_frame = [&](size_t k) { return captured_setpoints[k % captured_setpoints.size()]; };
  auto reflected_frame = [&](size_t k) { return captured_firmware[k % captured_firmware.size()]; };

  uint32_t rogue_sent = 0;
  for (uint16_t k = 0; k < 60; ++k) {  // paced: every kind, one after the other
    rogue.send(unsigned_frame(k));
    rogue.send(forged_frame(k));
    rogue.send(foreign_frame(k));
    rogue.send(tampered_frame(k));
    rogue.send(flipped_frame(k));
    rogue.send(replayed_frame(k));
    rogue.send(reflected_frame(k));
    rogue_sent += 7;
    sleep_ms(5);
  }
  // The flood: bursts of 1000 frames as fast as the line takes them, 5 ms apart, for five
  // times the failsafe timeout (300 ms) and at least 5000 frames. Hundreds of times what a
  // real channel carries, but the pauses keep it near what the firmware host verifies, so
  // that the emulator's 64 KB radio buffer rarely overflows: an overflow drops genuine frames
  // too, which is jamming (not something signing can stop), not the injection tested here.
  const auto flood_start = std::chrono::steady_clock::now();
  auto flood_elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - flood_start).count();
  };
  int flood = 0;
  for (int k = 0; k < 5000 || flood_elapsed_s() < 1.5; ++k) {
    const uint16_t s = static_cast<uint16_t>(k);
    switch (k % 6) {
      case 0: rogue.send(unsigned_frame(s)); break;
      case 1: rogue.send(forged_frame(s)); break;
      case 2: rogue.send(tampered_frame(s)); break;
      case 3: rogue.send(replayed_frame(s)); break;
      case 4: rogue.send(flipped_frame(s)); break;
      default: rogue.send(reflected_frame(s)); break;
    }
    ++rogue_sent;
    ++flood;
    if (k % 200 == 0) rogue.receive();  // keep the sniffer's queue drained
    if (k % 1000 == 999) sleep_ms(5);
  }
  const double flood_s = flood_elapsed_s();
  sleep_ms(300);

  // Phase 3: the genuine station still has control.
  station.set_yaw(0.1f);
  const long i3 = wait_for_pulse(pwm_log, p3, static_cast<std::size_t>(i2), 10.0);
  ASSERT_GE(i3, 0) << firmware.stderr_text();
  sleep_ms(300);
  station.stop();
  ASSERT_GE(wait_for_pulse(pwm_log, 1500, static_cast<std::size_t>(i3), 10.0), 0);
  const auto code = firmware.terminate(10.0);
  EXPECT_TRUE(code.has_value() && *code == 0) << firmware.stderr_text();
  emulator.terminate(10.0);

  // Exactly the genuine pulses, in order: no rogue value, no neutral while the genuine
  // stream ran (the flood did not starve it into the failsafe).
  std::vector<long> pulses;
  for (const auto& row : test::read_pwm_log(pwm_log)) pulses.push_back(row.pulse_us);
  EXPECT_EQ(pulses, (std::vector<long>{1500, p1, p2, p3, 1500}));
  for (long p : pulses) {
    EXPECT_NE(p, rogue_high);
    EXPECT_NE(p, rogue_low);
  }
  const std::string log = firmware.stderr_text();
  const unsigned long unsigned_n = reason_count(log, "unsigned");
  const unsigned long bad_tag = reason_count(log, "bad_tag");
  const unsigned long replay = reason_count(log, "replay");
  const unsigned long unknown_link = reason_count(log, "unknown_link");
  std::printf(
      "rogue: %u frames injected (flood of %d in %.2f s = %.0f frames/s); firmware rejected "
      "unsigned=%lu bad_tag=%lu replay=%lu unknown_link=%lu; genuine station sent %u set-points, "
      "%u firmware messages authentic, %u not\n%s\n",
      rogue_sent, flood, flood_s, flood / flood_s, unsigned_n, bad_tag, replay, unknown_link,
      station.sent(), station.firmware_authentic(), station.firmware_rejected(),
      emulator.stderr_text().c_str());
  EXPECT_GT(unsigned_n, 0u) << log;
  EXPECT_GT(bad_tag, 0u) << log;
  EXPECT_GT(replay, 0u) << log;
  EXPECT_GT(unknown_link, 0u) << log;
  // Every rogue frame that went on the air (radio R's delivered count: its parser may drop
  // a frame the busy machine split past its timeout) was rejected and counted, unless the
  // emulator had to drop bytes the firmware left queued (its "overflowed" counter for B).
  std::smatch overflow;
  const std::string air = emulator.stderr_text();
  ASSERT_TRUE(std::regex_search(air, overflow, std::regex("radio=B .*?overflowed=([0-9]+)")))
      << air;
  const unsigned long rejected = unsigned_n + bad_tag + replay + unknown_link;
  std::smatch on_air;
  ASSERT_TRUE(std::regex_search(air, on_air, std::regex("radio=R .*?delivered=([0-9]+)"))) << air;
  EXPECT_LE(std::stoul(on_air[1].str()), static_cast<unsigned long>(rogue_sent));
  if (overflow[1].str() == "0") {
    EXPECT_EQ(rejected, std::stoul(on_air[1].str())) << log;
  } else {
    EXPECT_GE(rejected, 420u + 5000u) << log;  // the paced frames and thousands of the flood
  }
  EXPECT_GT(station.firmware_authentic(), 0u);
  EXPECT_EQ(station.firmware_rejected(), 0u);
  std::remove(pwm_log.c_str());
  std::remove(key_file.c_str());
}

}  // namespace
}  // namespace firmware
}  // namespace pasillo
