// core::scip::Responder, the one sensor end of SCIP 2.0: its replies against
// the golden vectors of the specification and of a real URG-04LX-UG01
// (shared/data/scip/), every status rule (SS, BM, GD with the laser off,
// ranges, malformed commands), counted and skipped streams, a paced port,
// RS, and core::scip::Session driving it through probe, SS, retries and
// steady scanning.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/scip/responder.hpp"
#include "core/scip/session.hpp"
#include "tests/core/scip/scip_test_util.hpp"

namespace pasillo {
namespace {

namespace scip = core::scip;
using core::link::LaserAction;
using core::link::LaserStateCode;

// The host end of the wire: replies collected whole, rate changes recorded.
struct Port : scip::ResponderPort {
  std::string out;                                       // bytes not yet taken by the host
  std::vector<std::string> replies;                      // every reply, whole
  std::vector<scip::ReplyInfo> infos;                    // and what it was
  std::vector<std::pair<std::string, uint32_t>> chunks;  // replies not yet taken, with their rate
  std::vector<uint32_t> bauds;                           // set_baud calls
  uint32_t rate = 19200u;                                // the line's rate [bit/s]
  bool paced = false;                                    // busy() while out is not empty

  void write(const uint8_t* reply, size_t n, const scip::ReplyInfo& info) override {
    const std::string r(reinterpret_cast<const char*>(reply), n);
    out += r;
    replies.push_back(r);
    infos.push_back(info);
    chunks.emplace_back(r, rate);
  }
  void set_baud(uint32_t baud) override {
    bauds.push_back(baud);
    rate = baud;
  }
  bool busy() const override { return paced && !out.empty(); }
  std::string take() {
    std::string s;
    s.swap(out);
    return s;
  }
};

// Values per step: steps 44..725 of a counter pattern, changed every revolution.
struct Source : scip::ResponderScanSource {
  uint32_t revolution = 0;
  bool empty = false;
  bool next_scan(uint32_t* raw, size_t count) override {
    if (empty) return false;
    for (size_t i = 0; i < count; ++i) {
      raw[i] = static_cast<uint32_t>((i * 7u + revolution * 13u) % 4000u) + 20u;
    }
    ++revolution;
    return true;
  }
};

// shared/data/scip/spec_vectors.txt: kind -> list of "a|b" fields.
std::multimap<std::string, std::vector<std::string>> spec_vectors() {
  std::multimap<std::string, std::vector<std::string>> v;
  std::istringstream in(scip_test::read_shared("data/scip/spec_vectors.txt"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    size_t at = 0;
    for (;;) {
      const size_t bar = line.find('|', at);
      fields.push_back(line.substr(at, bar == std::string::npos ? std::string::npos : bar - at));
      if (bar == std::string::npos) break;
      at = bar + 1;
    }
    v.emplace(fields[0], std::vector<std::string>(fields.begin() + 1, fields.end()));
  }
  return v;
}

std::vector<std::string> lines_of(const std::string& reply) {
  std::vector<std::string> out;
  std::istringstream in(reply);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  while (!out.empty() && out.back().empty()) out.pop_back();  // the reply's closing LF
  return out;
}

class ResponderTest : public ::testing::Test {
 protected:
  void SetUp() override { make(scip::ResponderConfig()); }
  void make(const scip::ResponderConfig& c) {
    ASSERT_TRUE(c.validate().is_ok());
    config_ = c;
    port_ = Port();
    responder_.reset(new scip::Responder(config_, source_, port_));
  }
  // Sends one command line, returns the replies it produced.
  std::string ask(const std::string& line) {
    const std::string l = line + "\n";
    const size_t before = port_.replies.size();
    responder_->receive(reinterpret_cast<const uint8_t*>(l.data()), l.size(), now_);
    std::string r;
    for (size_t i = before; i < port_.replies.size(); ++i) r += port_.replies[i];
    port_.out.clear();
    return r;
  }
  void advance(uint32_t ms) {
    for (uint32_t t = 0; t < ms; ++t) {
      ++now_;
      responder_->poll(now_);
    }
  }
  std::vector<scip_test::Event> parse(const std::string& bytes) {
    std::vector<scip_test::Event> ev;
    scip_test::feed_all(parser_, bytes, &ev);
    return ev;
  }

  scip::ResponderConfig config_;
  Source source_;
  Port port_;
  std::unique_ptr<scip::Responder> responder_;
  uint32_t now_ = 1000;
  std::vector<uint32_t> storage_ = std::vector<uint32_t>(core::kMaxScanReadings);
  scip::ScipParser parser_{storage_.data(), storage_.size()};
};

TEST_F(ResponderTest, ParameterLinesAreTheSpecificationsVectors) {
  const auto spec = spec_vectors();
  std::vector<std::string> want;
  for (auto it = spec.equal_range("param").first; it != spec.equal_range("param").second; ++it) {
    want.push_back(it->second[0]);
  }
  ASSERT_EQ(want.size(), 12u);
  const std::vector<std::string> pp = lines_of(ask("PP"));
  ASSERT_EQ(pp.size(), 10u);  // echo, status, 8 parameters
  EXPECT_EQ(pp[0], "PP");
  // status "00" + its checksum: the vector checksum|00|P
  const auto zero = spec.find("checksum");
  ASSERT_EQ(zero->second[0], "00");
  EXPECT_EQ(pp[1], "00" + zero->second[1]);
  for (size_t i = 2; i < pp.size(); ++i) {
    EXPECT_NE(std::find(want.begin(), want.end(), pp[i]), want.end()) << pp[i];
  }
  const std::vector<std::string> vv = lines_of(ask("VV"));
  EXPECT_NE(std::find(vv.begin(), vv.end(), "PROD:SOKUIKI Sensor URG-04LX;["), vv.end());
  EXPECT_NE(std::find(vv.begin(), vv.end(), "PROT:SCIP 2.0;N"), vv.end());
  EXPECT_NE(std::find(vv.begin(), vv.end(), "VEND:Hokuyo Automatic Co.,Ltd.;["), vv.end());
  const std::vector<std::string> ii = lines_of(ask("II"));
  EXPECT_NE(std::find(ii.begin(), ii.end(), "STAT:Sensor works well.;8"), ii.end());
  EXPECT_NE(std::find(ii.begin(), ii.end(), "LASR:OFF;" + scip_test::cs("LASR:OFF")), ii.end());
  EXPECT_NE(std::find(ii.begin(), ii.end(), "TIME:0003E8;" + scip_test::cs("TIME:0003E8")),
            ii.end());  // now 1000 ms, hexadecimal
}

TEST_F(ResponderTest, IdentityLinesMatchTheRealSensorsForm) {
  // The real VV of a URG-04LX-UG01: the same keys in the same order, each line checksummed.
  const std::string real = scip_test::read_shared("data/scip/vv_bm_urg04lx_ug01.txt");
  const std::vector<std::string> real_lines = lines_of(real.substr(0, real.find("\n\n")));
  const std::vector<std::string> ours = lines_of(ask("VV"));
  ASSERT_EQ(ours.size(), real_lines.size());
  for (size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(ours[i].substr(0, 5), real_lines[i].substr(0, 5)) << i;
    if (i >= 2) {
      const size_t semi = ours[i].rfind(';');
      EXPECT_EQ(ours[i].substr(semi + 1), scip_test::cs(ours[i].substr(0, semi)));
    }
  }
  EXPECT_EQ(ours[0], "VV");
  EXPECT_EQ(ours[1], real_lines[1]);  // 00P
  const auto ev = parse(ask("VV") + ask("PP") + ask("II"));
  EXPECT_EQ(scip_test::frames_of(ev).size(), 3u);
  EXPECT_TRUE(scip_test::rejections_of(ev).empty());
}

TEST_F(ResponderTest, ScanDataUsesTheSpecificationsEncodings) {
  // decode|CB|1234 (2 characters), decode|1Dh|5432 (3), decode|m2@0|16000000 (timestamp).
  struct One : scip::ResponderScanSource {
    bool next_scan(uint32_t* raw, size_t count) override {
      for (size_t i = 0; i < count; ++i) raw[i] = 20u;
      raw[384 - 44] = 1234u;
      raw[385 - 44] = 5432u;
      return true;
    }
  } one;
  Port port;
  scip::ResponderConfig c;
  c.scan_period_ms = 0;  // revolutions by revolve() only
  scip::Responder r(c, one, port);
  const std::string bm = "BM\n";
  r.receive(reinterpret_cast<const uint8_t*>(bm.data()), bm.size(), 0u);
  ASSERT_TRUE(r.laser_on());
  ASSERT_TRUE(r.revolve(16000000u));
  const std::string gs = "GS0384038400;x\nGD0385038500\n";
  r.receive(reinterpret_cast<const uint8_t*>(gs.data()), gs.size(), 0u);
  ASSERT_EQ(port.replies.size(), 3u);
  EXPECT_EQ(port.replies[1], "GS0384038400;x\n00P\nm2@0" + scip_test::cs("m2@0") + "\nCB" +
                                 scip_test::cs("CB") + "\n\n");
  EXPECT_EQ(port.replies[2], "GD0385038500\n00P\nm2@0" + scip_test::cs("m2@0") + "\n1Dh" +
                                 scip_test::cs("1Dh") + "\n\n");
  EXPECT_TRUE(port.infos[2].scan);
  EXPECT_EQ(port.infos[2].sensor_ms, 16000000u);
}

TEST_F(ResponderTest, StatusRules) {
  struct Case {
    const char* line;
    const char* status;
  };
  for (const Case& k : {Case{"SCIP2.0", "0E"},
                        Case{"QT", "00"},
                        Case{"GD0044072500", "10"},
                        Case{"BM", "00"},
                        Case{"BM", "02"},
                        Case{"SS019200", "03"},
                        Case{"SS038400", "04"},
                        Case{"SS230400", "02"},
                        Case{"SS999999", "02"},
                        Case{"MS0044080000000", "04"},
                        Case{"MS0500010000000", "05"},
                        Case{"GD0044990001", "04"},
                        Case{"XX", "0E"},
                        Case{"MS0044", "0C"},
                        Case{"MSx044072500000", "01"},
                        Case{"MS0044y72500000", "02"},
                        Case{"MS00440725z0000", "03"},
                        Case{"MS0044072500-00", "06"},
                        Case{"MS004407250000?", "07"},
                        Case{"GD00440725a0", "03"},
                        Case{"SS11520x", "01"},
                        Case{"VV;12345678901234567", "0G"},
                        Case{"VV;a b", "0H"}}) {
    const std::vector<std::string> l = lines_of(ask(k.line));
    ASSERT_GE(l.size(), 2u) << k.line;
    EXPECT_EQ(l[0], k.line);  // echoed as received
    EXPECT_EQ(l[1], std::string(k.status) + scip_test::cs(k.status)) << k.line;
  }
  EXPECT_EQ(responder_->stats().bad_commands, 18u);
  EXPECT_TRUE(port_.bauds.empty());
  // A line over the limit is ignored and counted, the next one answered.
  ask(std::string(scip::kResponderMaxLine + 1u, 'A'));
  EXPECT_EQ(responder_->stats().lines_too_long, 1u);
  EXPECT_EQ(lines_of(ask("QT"))[1], "00P");
}

TEST_F(ResponderTest, SsMovesThePortAfterTheReplyAndRsBringsThePowerOnRateBack) {
  EXPECT_EQ(responder_->baud(), 19200u);
  const std::string ss = ask("SS115200");
  EXPECT_EQ(ss, "SS115200\n00P\n\n");
  EXPECT_EQ(port_.bauds, std::vector<uint32_t>{115200u});
  EXPECT_EQ(responder_->baud(), 115200u);
  EXPECT_EQ(lines_of(ask("SS115200"))[1], "03" + scip_test::cs("03"));  // already there
  const std::vector<std::string> ii = lines_of(ask("II"));
  EXPECT_NE(
      std::find(ii.begin(), ii.end(), "SBPS:115200[bps];" + scip_test::cs("SBPS:115200[bps]")),
      ii.end());
  ask("MS0044072500000");
  EXPECT_TRUE(responder_->streaming());
  EXPECT_EQ(ask("RS"), "RS\n00P\n\n");
  EXPECT_FALSE(responder_->streaming());
  EXPECT_FALSE(responder_->laser_on());
  EXPECT_EQ(port_.bauds, (std::vector<uint32_t>{115200u, 19200u}));
}

TEST_F(ResponderTest, EndlessStreamEveryPeriodAndQtStops) {
  EXPECT_EQ(ask("MS0044072500000"), "MS0044072500000\n00P\n\n");
  advance(1000);
  const std::string bytes = port_.take();
  const auto frames = scip_test::frames_of(parse(bytes));
  ASSERT_EQ(frames.size(), 10u);  // one per 100 ms
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].frame.status.raw[0], '9');
    EXPECT_EQ(frames[k].frame.command.scans, 0u);
    EXPECT_EQ(frames[k].frame.timestamp_raw, 1100u + 100u * k);
    ASSERT_EQ(frames[k].ranges.size(), 682u);
    EXPECT_EQ(frames[k].ranges[5], (5u * 7u + k * 13u) % 4000u + 20u);
  }
  EXPECT_TRUE(scip_test::rejections_of(parse(bytes)).empty());
  ask("QT");
  advance(500);
  EXPECT_TRUE(port_.out.empty());
  EXPECT_EQ(responder_->stats().scans_sent, 10u);
}

TEST_F(ResponderTest, CountedSkippedClusteredStreamEndsWithTheLaserOff) {
  // MD, steps 44..725, cluster 3, skip 1, 3 scans, tag: remaining 2, 1, 0 in the echoes.
  ask("MD0044072503103;t");
  advance(1000);
  const auto frames = scip_test::frames_of(parse(port_.take()));
  ASSERT_EQ(frames.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(frames[k].frame.command.scans, 2u - k);
    EXPECT_EQ(frames[k].frame.encoding_width, 3u);
    EXPECT_EQ(frames[k].frame.timestamp_raw, 1100u + 200u * k);  // every other revolution
    ASSERT_EQ(frames[k].ranges.size(), 228u);                    // ceil(682 / 3)
    // a cluster reads its nearest distance
    const uint32_t rev = static_cast<uint32_t>(2u * k);
    uint32_t want = 0xFFFFFFFFu;
    for (uint32_t i = 0; i < 3; ++i) want = std::min(want, (i * 7u + rev * 13u) % 4000u + 20u);
    EXPECT_EQ(frames[k].ranges[0], want);
  }
  EXPECT_FALSE(responder_->streaming());
  EXPECT_FALSE(responder_->laser_on());
}

TEST_F(ResponderTest, PacedPortGetsTheNewestRevolutionWhenFree) {
  port_.paced = true;
  ask("MS0044072500000");
  advance(100);
  ASSERT_EQ(port_.replies.size(), 2u);  // 00 reply was taken by ask(); the first scan queued
  advance(300);                         // the host reads nothing: scans wait, none is queued
  EXPECT_EQ(port_.replies.size(), 2u);
  EXPECT_EQ(responder_->wait_ms(now_), 100u);
  port_.out.clear();  // the line is free
  EXPECT_EQ(responder_->wait_ms(now_), 0u);
  advance(1);
  ASSERT_EQ(port_.replies.size(), 3u);
  EXPECT_EQ(port_.infos[2].sensor_ms, 1400u);  // the newest revolution
}

TEST_F(ResponderTest, SourceWithoutScansKeepsThePreviousValues) {
  ask("BM");
  source_.empty = true;
  advance(100);
  EXPECT_EQ(responder_->stats().source_misses, 1u);
  const auto frames = scip_test::frames_of(parse(ask("GS0044004400")));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].ranges[0], 20u);  // revolution 0, measured at BM
  EXPECT_EQ(frames[0].frame.timestamp_raw, 1000u);
}

TEST(ResponderConfig, Validate) {
  scip::ResponderConfig c;
  EXPECT_TRUE(c.validate().is_ok());
  c.power_on_baud = 9600u;
  EXPECT_STREQ(c.validate().field, "power_on_baud");
  c = scip::ResponderConfig();
  c.last_step = 769u;
  EXPECT_STREQ(c.validate().field, "last_step");
  c = scip::ResponderConfig();
  c.first_step = 700u;
  c.last_step = 600u;
  EXPECT_STREQ(c.validate().field, "first_step");
  c = scip::ResponderConfig();
  c.firmware = "1;2";
  EXPECT_STREQ(c.validate().field, "firmware");
  c = scip::ResponderConfig();
  c.scan_period_ms = 10001u;
  EXPECT_STREQ(c.validate().field, "scan_period_ms");
}

// core::scip::Session against the Responder over a wire that carries bytes only when both
// ends are at the same rate, and that can lose replies.
class SessionOnResponder : public ::testing::Test, public scip::SessionPort {
 protected:
  size_t write(const uint8_t* data, size_t n) override {
    if (host_baud_ == responder_.baud()) responder_.receive(data, n, now_);
    return n;
  }
  bool set_baud(uint32_t baud) override {
    host_baud_ = baud;
    return true;
  }
  struct Sink : scip::ScanSink {
    std::vector<std::vector<uint32_t>> scans;
    std::vector<uint32_t> stamps;
    void on_scan(const scip::ScanDelivery& s) override {
      scans.emplace_back(s.raw, s.raw + s.count);
      stamps.push_back(s.sensor_ms);
    }
  };
  void step() {
    ++now_;
    responder_.poll(now_);
    std::string bytes;
    for (const auto& chunk : port_.chunks) {
      if (chunk.second == host_baud_) bytes += chunk.first;  // else garbage at the wrong rate
    }
    port_.chunks.clear();
    port_.out.clear();
    if (lose_next_ > 0 && !bytes.empty()) {
      --lose_next_;
      bytes.clear();  // line noise ate the reply
    }
    if (!bytes.empty()) {
      session_.receive(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), now_, sink_);
    }
    session_.poll(now_, *this);
  }
  void run(uint32_t ms) {
    for (uint32_t i = 0; i < ms; ++i) step();
  }

  uint32_t now_ = 0;
  uint32_t host_baud_ = 0;
  int lose_next_ = 0;
  Source source_;
  Port port_;
  scip::ResponderConfig responder_config_;
  scip::Responder responder_{responder_config_, source_, port_};
  scip::SessionConfig session_config_;
  std::vector<uint32_t> ranges_ = std::vector<uint32_t>(700);
  scip::Identity identity_{};
  scip::Session session_{session_config_, ranges_.data(), ranges_.size(), &identity_};
  Sink sink_;
};

TEST_F(SessionOnResponder, ProbesSwitchesWithSsAndScansSteadily) {
  ASSERT_TRUE(session_.command(LaserAction::kInit, now_));
  for (int i = 0; i < 5000 && session_.initialising(); ++i) step();
  ASSERT_EQ(session_.phase(), scip::SessionPhase::kReady)
      << scip::session_fault_name(session_.failure().fault);
  ASSERT_TRUE(session_.command(LaserAction::kStart, now_));
  run(300);
  ASSERT_EQ(session_.state(), LaserStateCode::kSending)
      << scip::session_fault_name(session_.failure().fault);
  EXPECT_EQ(session_.stats().baud_switches, 1u);  // found at 19200, moved to 115200
  EXPECT_EQ(host_baud_, 115200u);
  EXPECT_EQ(responder_.baud(), 115200u);
  EXPECT_STREQ(identity_.product, "SOKUIKI Sensor URG-04LX");
  EXPECT_EQ(session_.angle_model().amin, 44u);
  EXPECT_EQ(session_.angle_model().amax, 725u);
  const size_t before = sink_.scans.size();
  run(2000);
  EXPECT_EQ(sink_.scans.size() - before, 20u);  // steady: one per 100 ms
  for (size_t k = 1; k < sink_.scans.size(); ++k) {
    EXPECT_EQ(sink_.stamps[k] - sink_.stamps[k - 1], 100u);
    ASSERT_EQ(sink_.scans[k].size(), 682u);
  }
  EXPECT_EQ(session_.stats().frames_rejected, 0u);
  EXPECT_EQ(responder_.stats().bad_commands, 0u);
  ASSERT_TRUE(session_.command(LaserAction::kStop, now_));
  run(500);
  EXPECT_EQ(session_.state(), LaserStateCode::kStopped);
  EXPECT_FALSE(responder_.streaming());
}

TEST_F(SessionOnResponder, LostRepliesAreRetried) {
  ASSERT_TRUE(session_.command(LaserAction::kInit, now_));
  // Let the probe find the sensor, then lose the next two replies (SCIP2.0 and its retry).
  for (int i = 0; i < 5000 && session_.phase() == scip::SessionPhase::kProbe; ++i) step();
  lose_next_ = 2;
  for (int i = 0; i < 5000 && session_.initialising(); ++i) step();
  ASSERT_EQ(session_.phase(), scip::SessionPhase::kReady)
      << scip::session_fault_name(session_.failure().fault);
  EXPECT_GE(session_.stats().retries, 2u);
  ASSERT_TRUE(session_.command(LaserAction::kStart, now_));
  run(1000);
  EXPECT_EQ(session_.state(), LaserStateCode::kSending);
  EXPECT_GE(sink_.scans.size(), 8u);
}

}  // namespace
}  // namespace pasillo
