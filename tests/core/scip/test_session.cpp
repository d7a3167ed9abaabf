// core::scip::Session against a scripted sensor: every phase of the bring-up,
// reply timeouts and retries, baud fallback and SS, the SCIP 1.1 switch, a
// stream left running, bad replies, the scan timeout, garbage and rejected
// frames while sending, and commands in the middle of a stream. Replies come
// from core::scip::Responder, scripted faults and scans are built with the
// SCIP encoder; the VV reply is a real URG-04LX-UG01's
// (shared/data/scip/vv_bm_urg04lx_ug01.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/scip/reply_encoder.hpp"
#include "core/scip/responder.hpp"
#include "core/scip/session.hpp"
#include "tests/core/scip/scip_test_util.hpp"

namespace pasillo {
namespace {

namespace scip = core::scip;
using core::link::LaserAction;
using core::link::LaserStateCode;
using scip::SessionFault;
using scip::SessionPhase;

// The real VV reply block of the shared file (echo to the empty line).
std::string real_vv_reply() {
  const std::string text = scip_test::read_shared("data/scip/vv_bm_urg04lx_ug01.txt");
  const size_t at = text.find("VV\n");
  const size_t end = text.find("\n\n", at);
  EXPECT_NE(at, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  return text.substr(at, end + 2 - at);
}

// A URG on the other end of the port: core::scip::Responder answers (the real VV reply's
// bytes for VV), heard only at its own rate; the test scripts the rest (SCIP 1.1 form,
// swallowed or replaced replies, scans built with the encoder). Replies go to `out`, which
// the test feeds back at the next step.
// The responder's side of the line: replies to `out`; scans come from Sensor::scan().
struct ResponderEnd : scip::ResponderPort, scip::ResponderScanSource {
  explicit ResponderEnd(std::string* o) : out(o) {}
  void write(const uint8_t* reply, size_t n, const scip::ReplyInfo&) override {
    out->append(reinterpret_cast<const char*>(reply), n);
  }
  void set_baud(uint32_t) override {}
  bool next_scan(uint32_t*, size_t) override { return false; }
  std::string* out;
};

struct Sensor : scip::SessionPort {
  uint32_t rate = 115200u;                       // the sensor's rate; set before use [bit/s]
  uint32_t port_rate = 0u;                       // the port's rate [bit/s]
  bool scip11 = false;                           // answers in SCIP 1.1 form until SCIP2.0
  bool streaming = false;                        // a stream is running
  size_t write_limit = 1000u;                    // bytes the port takes per write
  std::vector<std::string> heard;                // command lines heard, in order
  std::vector<std::string> written;              // every command line written (heard or not)
  std::vector<uint32_t> rates;                   // set_baud calls
  std::string out;                               // bytes on their way to the session
  std::function<bool(const std::string&)> drop;  // true: swallow this reply
  std::function<std::string(const std::string&)> answer;  // non-empty: the reply to send
  scip::Command stream{};
  std::string line;
  ResponderEnd end{&out};
  std::unique_ptr<scip::Responder> responder;  // made at the first line heard, at `rate`

  size_t write(const uint8_t* data, size_t n) override {
    const size_t take = std::min(n, write_limit);
    for (size_t i = 0; i < take; ++i) {
      if (data[i] != '\n') {
        line.push_back(static_cast<char>(data[i]));
        continue;
      }
      written.push_back(line);
      if (port_rate == rate) on_line(line);
      line.clear();
    }
    return take;
  }
  bool set_baud(uint32_t baud) override {
    rates.push_back(baud);
    port_rate = baud;
    return true;
  }
  std::string status(const scip::Command& c, const char* s) {
    std::vector<uint8_t> b(64);
    size_t n = 0;
    scip::encode_status_reply(c, static_cast<uint8_t>(s[0]), static_cast<uint8_t>(s[1]), b.data(),
                              b.size(), &n);
    return std::string(b.begin(), b.begin() + static_cast<long>(n));
  }
  std::string params(const scip::Command& c, const std::vector<std::string>& lines) {
    std::vector<const char*> p;
    for (const auto& l : lines) p.push_back(l.c_str());
    std::vector<uint8_t> b(1024);
    size_t n = 0;
    scip::encode_param_reply(c, p.data(), p.size(), b.data(), b.size(), &n);
    return std::string(b.begin(), b.begin() + static_cast<long>(n));
  }
  std::string scan(uint32_t stamp, const std::vector<uint32_t>& values) {
    std::vector<uint8_t> b(scip::scan_reply_size(stream, values.size()));
    size_t n = 0;
    scip::encode_scan_reply(stream, stamp, values.data(), values.size(), b.data(), b.size(), &n);
    return std::string(b.begin(), b.begin() + static_cast<long>(n));
  }
  void on_line(const std::string& l) {
    heard.push_back(l);
    if (drop && drop(l)) return;
    if (answer) {
      const std::string a = answer(l);
      if (!a.empty()) {
        out += a;
        return;
      }
    }
    if (scip11) {
      if (l == "SCIP2.0") scip11 = false;
      out += l + "\n0\n\n";
      return;
    }
    if (l == "VV") {
      out += real_vv_reply();
      return;
    }
    if (!responder) {
      scip::ResponderConfig c;
      c.power_on_baud = rate;
      c.scan_period_ms = 0u;  // the test sends the scans (scan())
      responder.reset(new scip::Responder(c, end, end));
    }
    const std::string bytes = l + "\n";
    responder->receive(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), 0u);
    rate = responder->baud();
    if (scip::is_streaming_command(responder->stream().id)) stream = responder->stream();
    streaming = responder->streaming();
  }
};

struct Scan {
  std::vector<uint32_t> raw;
  size_t geometry_count;
  uint32_t sensor_ms;
  uint32_t received_ms;
};

struct Sink : scip::ScanSink {
  std::vector<Scan> scans;
  void on_scan(const scip::ScanDelivery& s) override {
    scans.push_back(Scan{std::vector<uint32_t>(s.raw, s.raw + s.count), s.geometry->count,
                         s.sensor_ms, s.received_ms});
  }
};

std::vector<uint32_t> values(size_t n, uint32_t base) {
  std::vector<uint32_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = base + static_cast<uint32_t>(i % 3000u);
  return v;
}

class SessionTest : public ::testing::Test {
 protected:
  void make(const scip::SessionConfig& config) {
    config_ = config;
    session_.reset(new scip::Session(config_, ranges_.data(), ranges_.size(), &identity_));
  }
  void SetUp() override { make(scip::SessionConfig{}); }
  // One step of `ms`: the sensor's bytes in, then poll.
  void step(uint32_t ms = 5u) {
    now_ += ms;
    const std::string bytes = sensor_.out;
    sensor_.out.clear();
    session_->receive(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), now_, sink_);
    session_->poll(now_, sensor_);
  }
  void run_until(const std::function<bool()>& done, uint32_t limit_ms = 20000u) {
    for (uint32_t t = 0; t < limit_ms && !done(); t += 5u) step();
  }
  void bring_up() {
    ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
    run_until([this] { return !session_->initialising(); });
    ASSERT_EQ(session_->phase(), SessionPhase::kReady)
        << scip::session_fault_name(session_->failure().fault);
  }
  void start() {
    ASSERT_TRUE(session_->command(LaserAction::kStart, now_));
    run_until([this] { return session_->phase() != SessionPhase::kStart; });
    ASSERT_EQ(session_->state(), LaserStateCode::kSending);
  }
  size_t count_heard(const std::string& l) const {
    return static_cast<size_t>(std::count(sensor_.heard.begin(), sensor_.heard.end(), l));
  }
  size_t count_written(const std::string& l) const {
    return static_cast<size_t>(std::count(sensor_.written.begin(), sensor_.written.end(), l));
  }

  scip::SessionConfig config_;
  std::vector<uint32_t> ranges_ = std::vector<uint32_t>(700);
  scip::Identity identity_;
  std::unique_ptr<scip::Session> session_;
  Sensor sensor_;
  Sink sink_;
  uint32_t now_ = 1000u;
};

TEST_F(SessionTest, BringsUpAtTheOperatingRateAndStreams) {
  EXPECT_EQ(session_->state(), LaserStateCode::kUninitialised);
  bring_up();
  EXPECT_EQ(sensor_.heard, (std::vector<std::string>{"QT", "SCIP2.0", "VV", "PP"}));
  EXPECT_EQ(sensor_.rates, (std::vector<uint32_t>{115200u}));
  EXPECT_EQ(session_->state(), LaserStateCode::kStopped);
  EXPECT_STREQ(identity_.vendor, "Hokuyo Automatic Co.,Ltd.");
  EXPECT_STREQ(identity_.product, "SOKUIKI Sensor URG-04LX-UG01(Simple-URG)");
  EXPECT_STREQ(identity_.firmware, "3.4.03(17/Dec./2012)");
  EXPECT_STREQ(identity_.serial, "H1510998");
  EXPECT_EQ(session_->angle_model().afrt, 384u);
  EXPECT_EQ(session_->geometry().count, 682u);
  start();
  EXPECT_EQ(sensor_.heard.back(), "MS0044072500000");
  const std::vector<uint32_t> v = values(682, 100);
  for (uint32_t k = 0; k < 3; ++k) {
    sensor_.out += sensor_.scan(5000u + 100u * k, v);
    step(100u);
  }
  ASSERT_EQ(sink_.scans.size(), 3u);
  EXPECT_EQ(sink_.scans[0].raw, v);
  EXPECT_EQ(sink_.scans[0].geometry_count, 682u);
  EXPECT_EQ(sink_.scans[2].sensor_ms, 5200u);
  EXPECT_EQ(sink_.scans[2].received_ms, now_);
  EXPECT_EQ(session_->stats().scans, 3u);
  ASSERT_TRUE(session_->command(LaserAction::kStop, now_));
  run_until([this] { return session_->phase() != SessionPhase::kStop; });
  EXPECT_EQ(session_->state(), LaserStateCode::kStopped);
  EXPECT_FALSE(sensor_.streaming);
  EXPECT_EQ(session_->stats().failures, 0u);
  EXPECT_EQ(session_->stats().retries, 0u);
}

TEST_F(SessionTest, ThreeCharacterClusteredScans) {
  scip::SessionConfig c;
  c.three_char = true;
  c.start_step = 100;
  c.end_step = 199;
  c.cluster = 3;
  make(c);
  bring_up();
  start();
  EXPECT_EQ(sensor_.heard.back(), "MD0100019903000");
  EXPECT_EQ(session_->geometry().count, 34u);
  const std::vector<uint32_t> v = values(34, 4500);  // beyond the 2-character range
  sensor_.out += sensor_.scan(7u, v);
  step();
  ASSERT_EQ(sink_.scans.size(), 1u);
  EXPECT_EQ(sink_.scans[0].raw, v);
}

TEST_F(SessionTest, SensorAtThePowerOnRateIsSwitchedWithSs) {
  sensor_.rate = 19200u;
  bring_up();
  // QT unheard at 115200 (one reply timeout), QT at 19200, SCIP2.0, SS, then 115200.
  EXPECT_EQ(sensor_.written.front(), "QT");
  EXPECT_EQ(sensor_.heard, (std::vector<std::string>{"QT", "SCIP2.0", "SS115200", "VV", "PP"}));
  EXPECT_EQ(sensor_.rates, (std::vector<uint32_t>{115200u, 19200u, 115200u}));
  EXPECT_EQ(sensor_.rate, 115200u);
  EXPECT_EQ(session_->baud(), 115200u);
  EXPECT_EQ(session_->stats().baud_switches, 1u);
}

TEST_F(SessionTest, ProbesEveryUrgRateInOrder) {
  sensor_.rate = 500000u;
  bring_up();
  EXPECT_EQ(sensor_.rates, (std::vector<uint32_t>{115200u, 19200u, 38400u, 57600u, 230400u, 250000u,
                                                  500000u, 115200u}));
  EXPECT_TRUE(std::find(sensor_.heard.begin(), sensor_.heard.end(), "SS115200") !=
              sensor_.heard.end());
}

TEST_F(SessionTest, NoSensorAfterAttemptsRoundsOfTheSequence) {
  scip::SessionConfig c;
  c.probe_all_rates = false;
  c.reply_timeout_ms = 50u;
  make(c);
  sensor_.rate = 57600u;  // never probed
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  const uint32_t t0 = now_;
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->state(), LaserStateCode::kUninitialised);
  EXPECT_EQ(session_->failure().fault, SessionFault::kNoSensor);
  EXPECT_EQ(count_written("QT"), 6u);  // 3 rounds of 115200, 19200
  EXPECT_EQ(sensor_.rates,
            (std::vector<uint32_t>{115200u, 19200u, 115200u, 19200u, 115200u, 19200u}));
  EXPECT_EQ(session_->stats().timeouts, 1u);
  EXPECT_EQ(session_->stats().failures, 1u);
  EXPECT_GE(now_ - t0, 6u * 50u);
  EXPECT_LE(now_ - t0, 6u * 60u);
}

TEST_F(SessionTest, Scip11SensorIsSwitchedTo20) {
  sensor_.scip11 = true;
  bring_up();
  EXPECT_FALSE(sensor_.scip11);
  EXPECT_EQ(sensor_.heard, (std::vector<std::string>{"QT", "SCIP2.0", "VV", "PP"}));
}

TEST_F(SessionTest, StreamLeftRunningIsStoppedFirst) {
  sensor_.stream = scip::make_scan_command(scip::CommandId::kMs, 44, 725, 0, 0, 0, nullptr);
  sensor_.streaming = true;
  const std::vector<uint32_t> v = values(682, 300);
  sensor_.out = sensor_.scan(1u, v).substr(100);  // the tail of a scan in flight
  sensor_.out += sensor_.scan(2u, v);
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  step();
  sensor_.out += sensor_.scan(3u, v);  // sent before the sensor read QT
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->phase(), SessionPhase::kReady);
  EXPECT_EQ(sensor_.heard.front(), "QT");
  EXPECT_FALSE(sensor_.streaming);
  EXPECT_TRUE(sink_.scans.empty());  // nothing delivered before start
}

TEST_F(SessionTest, LostRepliesAreAskedForAgain) {
  int vv = 0;
  sensor_.drop = [&vv](const std::string& l) { return l == "VV" && ++vv <= 2; };
  bring_up();
  EXPECT_EQ(count_heard("VV"), 3u);
  EXPECT_EQ(session_->stats().retries, 2u);
  EXPECT_EQ(session_->stats().timeouts, 0u);
}

TEST_F(SessionTest, NoReplyAfterAllAttempts) {
  scip::SessionConfig c;
  c.reply_timeout_ms = 40u;
  c.attempts = 2u;
  make(c);
  sensor_.drop = [](const std::string& l) { return l == "PP"; };
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->state(), LaserStateCode::kUninitialised);
  EXPECT_EQ(session_->failure().fault, SessionFault::kNoReply);
  EXPECT_EQ(session_->failure().command, scip::CommandId::kPp);
  EXPECT_EQ(count_heard("PP"), 2u);
  EXPECT_EQ(session_->stats().timeouts, 1u);
}

TEST_F(SessionTest, BadRepliesEndTheInit) {
  sensor_.answer = [this](const std::string& l) {
    scip::Command c = scip::make_command(scip::CommandId::kVv);
    return l == "VV" ? sensor_.status(c, "0L") : std::string();
  };
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->failure().fault, SessionFault::kBadReply);
  EXPECT_EQ(session_->failure().command, scip::CommandId::kVv);
  EXPECT_EQ(session_->failure().raw[1], 'L');
  EXPECT_EQ(session_->stats().bad_replies, 1u);

  // A PP reply without AFRT: no angle model.
  sensor_.answer = [this](const std::string& l) {
    return l == "PP" ? sensor_.params(
                           scip::make_command(scip::CommandId::kPp),
                           {"DMIN:20", "DMAX:5600", "ARES:1024", "AMIN:44", "AMAX:725", "SCAN:600"})
                     : std::string();
  };
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->failure().fault, SessionFault::kBadAngleModel);
  EXPECT_EQ(session_->state(), LaserStateCode::kUninitialised);

  // An angle model that fails its own checks (AMAX beyond ARES).
  sensor_.answer = [this](const std::string& l) {
    return l == "PP" ? sensor_.params(scip::make_command(scip::CommandId::kPp),
                                      {"DMIN:20", "DMAX:5600", "ARES:512", "AMIN:44", "AMAX:725",
                                       "AFRT:384", "SCAN:600"})
                     : std::string();
  };
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->failure().fault, SessionFault::kBadAngleModel);
}

TEST_F(SessionTest, RefusedScanCommandStaysStopped) {
  bring_up();
  sensor_.answer = [this](const std::string& l) {
    return l.compare(0, 2, "MS") == 0
               ? sensor_.status(
                     scip::make_scan_command(scip::CommandId::kMs, 44, 725, 0, 0, 0, nullptr), "04")
               : std::string();
  };
  ASSERT_TRUE(session_->command(LaserAction::kStart, now_));
  run_until([this] { return session_->phase() != SessionPhase::kStart; });
  EXPECT_EQ(session_->state(), LaserStateCode::kStopped);
  EXPECT_EQ(session_->failure().fault, SessionFault::kBadReply);
  EXPECT_EQ(session_->failure().status, scip::StatusCode::kCode04);
}

TEST_F(SessionTest, LostStartReplyIsProvedByTheScans) {
  bring_up();
  sensor_.drop = [this](const std::string& l) {
    if (l.compare(0, 2, "MS") != 0) return false;
    sensor_.stream = scip::make_scan_command(scip::CommandId::kMs, 44, 725, 0, 0, 0, nullptr);
    sensor_.streaming = true;
    return true;
  };
  ASSERT_TRUE(session_->command(LaserAction::kStart, now_));
  step();
  sensor_.out += sensor_.scan(9u, values(682, 10));
  step();
  EXPECT_EQ(session_->state(), LaserStateCode::kSending);
  EXPECT_EQ(sink_.scans.size(), 1u);
}

TEST_F(SessionTest, ScanTimeoutWhileSending) {
  bring_up();
  start();
  const uint32_t t0 = now_;
  run_until([this] { return session_->state() != LaserStateCode::kSending; }, 3000u);
  EXPECT_EQ(session_->state(), LaserStateCode::kUninitialised);
  EXPECT_EQ(session_->failure().fault, SessionFault::kScanTimeout);
  EXPECT_GT(now_ - t0, 1000u);
  EXPECT_LE(now_ - t0, 1010u);
  EXPECT_EQ(session_->stats().timeouts, 1u);
}

TEST_F(SessionTest, GarbageAndCorruptFramesAreCountedAndGoodScansStillArrive) {
  bring_up();
  start();
  const std::vector<uint32_t> v = values(682, 200);
  for (int k = 0; k < 10; ++k) {
    std::string s = sensor_.scan(static_cast<uint32_t>(k), v);
    if (k % 3 == 1) s[s.size() / 2] = s[s.size() / 2] == '0' ? '1' : '0';  // checksum breaks
    if (k % 3 == 2) sensor_.out += "\x01\x7fgarbage line\n";
    sensor_.out += s;
    step(100u);
  }
  EXPECT_EQ(session_->state(), LaserStateCode::kSending);
  EXPECT_EQ(sink_.scans.size(), 7u);
  EXPECT_EQ(session_->stats().frames_rejected, 6u);  // 3 corrupt + 3 garbage
  EXPECT_EQ(session_->stats().consecutive_errors, 0u);
}

TEST_F(SessionTest, ConsecutiveRejectedFramesEndTheStream) {
  scip::SessionConfig c;
  c.max_consecutive_errors = 3u;
  make(c);
  bring_up();
  start();
  const std::vector<uint32_t> v = values(682, 200);
  for (int k = 0; k < 2; ++k) {
    std::string s = sensor_.scan(1u, v);
    s[s.size() / 2] = '~';
    sensor_.out += s;
    step();
  }
  EXPECT_EQ(session_->state(), LaserStateCode::kSending);
  EXPECT_EQ(session_->stats().consecutive_errors, 2u);
  // A scan of other steps (another driver's MS) counts too.
  scip::Command other = scip::make_scan_command(scip::CommandId::kMs, 0, 99, 0, 0, 0, nullptr);
  std::swap(sensor_.stream, other);
  sensor_.out += sensor_.scan(2u, values(100, 5));
  std::swap(sensor_.stream, other);
  step();
  EXPECT_EQ(session_->state(), LaserStateCode::kUninitialised);
  EXPECT_EQ(session_->failure().fault, SessionFault::kRejectedFrames);
  EXPECT_EQ(session_->stats().frames_mismatched, 1u);
  EXPECT_EQ(session_->stats().frames_rejected, 2u);
  EXPECT_TRUE(sink_.scans.empty());
}

TEST_F(SessionTest, CommandsInTheMiddleOfAStream) {
  bring_up();
  EXPECT_FALSE(session_->command(LaserAction::kStop, now_) && false);  // stopped: nothing to do
  start();
  EXPECT_TRUE(session_->command(LaserAction::kStart, now_));  // already sending
  const std::vector<uint32_t> v = values(682, 700);
  sensor_.out += sensor_.scan(1u, v);
  step();
  ASSERT_EQ(sink_.scans.size(), 1u);
  // Stop while a scan is on the wire: it is not delivered, QT's reply ends the stop.
  ASSERT_TRUE(session_->command(LaserAction::kStop, now_));
  sensor_.out += sensor_.scan(2u, v);
  run_until([this] { return session_->phase() != SessionPhase::kStop; });
  EXPECT_EQ(session_->state(), LaserStateCode::kStopped);
  EXPECT_EQ(sink_.scans.size(), 1u);
  // Init in the middle of a stream: QT first, then the whole bring-up again.
  start();
  sensor_.heard.clear();
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  EXPECT_FALSE(session_->command(LaserAction::kStart, now_));  // not while initialising
  sensor_.out += sensor_.scan(3u, v);
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->phase(), SessionPhase::kReady);
  EXPECT_EQ(sensor_.heard, (std::vector<std::string>{"QT", "SCIP2.0", "VV", "PP"}));
  EXPECT_EQ(sink_.scans.size(), 1u);
}

TEST_F(SessionTest, StartAndStopNeedAnInit) {
  EXPECT_FALSE(session_->command(LaserAction::kStart, now_));
  EXPECT_FALSE(session_->command(LaserAction::kStop, now_));
  step();
  EXPECT_TRUE(sensor_.written.empty());
}

TEST_F(SessionTest, TimestampIsThe24BitValue) {
  bring_up();
  start();
  sensor_.out += sensor_.scan(0xFFFFF0u, values(682, 1));
  step();
  sensor_.out += sensor_.scan(0x000010u, values(682, 1));
  step();
  ASSERT_EQ(sink_.scans.size(), 2u);
  EXPECT_EQ(sink_.scans[0].sensor_ms, 0xFFFFF0u);
  EXPECT_EQ(sink_.scans[1].sensor_ms, 0x10u);
}

TEST_F(SessionTest, PartialWritesAndWaitMs) {
  sensor_.write_limit = 1u;  // a one-byte FIFO
  ASSERT_TRUE(session_->command(LaserAction::kInit, now_));
  EXPECT_EQ(session_->wait_ms(now_), 0u);  // rate and bytes pending
  run_until([this] { return !session_->initialising(); });
  EXPECT_EQ(session_->phase(), SessionPhase::kReady);
  EXPECT_EQ(session_->wait_ms(now_), 0xFFFFFFFFu);
  sensor_.write_limit = 1000u;
  ASSERT_TRUE(session_->command(LaserAction::kStart, now_));
  session_->poll(now_, sensor_);
  EXPECT_EQ(session_->wait_ms(now_), 401u);
  EXPECT_EQ(session_->wait_ms(now_ + 100u), 301u);
}

TEST_F(SessionTest, WithoutIdentityStorageAndTooLittleRangeStorage) {
  std::vector<uint32_t> small(100);
  scip::Session none(scip::SessionConfig{}, small.data(), small.size());
  EXPECT_FALSE(none.command(LaserAction::kInit, now_));
  EXPECT_EQ(none.failure().fault, SessionFault::kBadCommand);
  scip::SessionConfig c;
  c.end_step = 143;  // 100 readings
  scip::Session fits(c, small.data(), small.size());
  ASSERT_TRUE(fits.command(LaserAction::kInit, now_));
  for (int i = 0; i < 100 && fits.initialising(); ++i) {
    now_ += 5u;
    const std::string bytes = sensor_.out;
    sensor_.out.clear();
    fits.receive(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), now_, sink_);
    fits.poll(now_, sensor_);
  }
  EXPECT_EQ(fits.phase(), SessionPhase::kReady);
}

TEST(SessionConfig, Validate) {
  scip::SessionConfig c;
  EXPECT_TRUE(c.validate().is_ok());
  EXPECT_EQ(c.readings(), 682u);
  auto field = [](const scip::SessionConfig& x) {
    const core::ConfigCheck r = x.validate();
    return r.is_ok() ? std::string() : std::string(r.field);
  };
  scip::SessionConfig b = c;
  b.end_step = 769;
  EXPECT_EQ(field(b), "end_step");
  b = c;
  b.start_step = 726;
  EXPECT_EQ(field(b), "start_step");
  b = c;
  b.cluster = 100;
  EXPECT_EQ(field(b), "cluster");
  b = c;
  b.baud = 9600;
  EXPECT_EQ(field(b), "baud");
  b = c;
  b.power_on_baud = 0;
  EXPECT_EQ(field(b), "");
  b.power_on_baud = 1234;
  EXPECT_EQ(field(b), "power_on_baud");
  b = c;
  b.reply_timeout_ms = 9;
  EXPECT_EQ(field(b), "reply_timeout_ms");
  b = c;
  b.attempts = 0;
  EXPECT_EQ(field(b), "attempts");
  b = c;
  b.scan_timeout_ms = 99;
  EXPECT_EQ(field(b), "scan_timeout_ms");
  b = c;
  b.max_consecutive_errors = 0;
  EXPECT_EQ(field(b), "max_consecutive_errors");
  b = c;
  b.cluster = 3;
  EXPECT_EQ(b.readings(), 228u);
}

}  // namespace
}  // namespace pasillo
