// The real `pasillo-urg-emulator` process over a pty, driven with SerialPort
// and checked with the core SCIP parser: replies, streams, baud changes,
// errors, fault injection, signals and options.
#include <gtest/gtest.h>

#include <signal.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/common/serial/pseudo_terminal.hpp"
#include "core/scip/angle_model.hpp"
#include "core/scip/status_code.hpp"
#include "test_support.hpp"

namespace scip = pasillo::core::scip;
using pasillo::test::EmulatorProcess;
using pasillo::test::Event;
using pasillo::test::OwnedFrame;
using pasillo::test::ScipClient;
using pasillo::test::TempDir;
using scip::CommandId;
using scip::FrameKind;

namespace {

const std::string kDat = std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";

const std::vector<std::vector<uint32_t>>& log_raw() {
  static const std::vector<std::vector<uint32_t>> raw = pasillo::test::read_dat_raw(kDat);
  return raw;
}

// An emulator on a pty link in its own folder, with a connected client at 19200 baud.
struct Session {
  explicit Session(std::vector<std::string> extra = {})
      : link(dir.file("urg")), process(dir, args(link, std::move(extra))) {}
  static std::vector<std::string> args(const std::string& link, std::vector<std::string> extra) {
    std::vector<std::string> a{"--log", kDat, "--pty-link", link};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  bool connect() {
    if (!process.started() || !process.wait_for_path(link, 5000)) return false;
    std::string error;
    return client.open(link, 19200, &error);
  }
  TempDir dir;
  std::string link;
  EmulatorProcess process;
  ScipClient client;
};

// The next good frame answering `id`, skipping others.
bool frame_for(ScipClient& client, CommandId id, OwnedFrame* frame, int timeout_ms = 3000) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          end - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0 || !client.next_frame(frame, static_cast<int>(left))) return false;
    if (frame->frame.command.id == id) return true;
  }
}

std::string status_of(const OwnedFrame& f) {
  return std::string(1, static_cast<char>(f.frame.status.raw[0])) +
         static_cast<char>(f.frame.status.raw[1]);
}

// The status characters of a raw "echo\nSS?\n\n" reply.
std::string raw_status(const std::string& reply, std::string* echo) {
  const std::size_t lf = reply.find('\n');
  if (lf == std::string::npos || reply.size() < lf + 4) return "";
  *echo = reply.substr(0, lf);
  return reply.substr(lf + 1, 2);
}

std::vector<uint32_t> expected_scan(std::size_t k, unsigned width) {
  std::vector<uint32_t> out;
  for (uint32_t v : log_raw()[k % log_raw().size()]) {
    out.push_back(pasillo::test::expected_wire_value(v, width));
  }
  return out;
}

std::vector<uint32_t> cluster_min(const std::vector<uint32_t>& v, std::size_t c) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < v.size(); i += c) {
    uint32_t best = 0;
    bool valid = false;
    for (std::size_t j = i; j < std::min(v.size(), i + c); ++j) {
      if (v[j] >= 20 && (!valid || v[j] < best)) {
        best = v[j];
        valid = true;
      }
    }
    out.push_back(valid ? best : v[i]);
  }
  return out;
}

}  // namespace

TEST(UrgEmulator, VersionParametersAndStateParse) {
  Session s;
  ASSERT_TRUE(s.connect());
  OwnedFrame f;
  ASSERT_TRUE(s.client.send("VV"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kVv, &f));
  EXPECT_EQ(f.frame.kind, FrameKind::kParameters);
  EXPECT_EQ(status_of(f), "00");
  EXPECT_NE(std::find(f.params.begin(), f.params.end(), "PROT:SCIP 2.0"), f.params.end());

  ASSERT_TRUE(s.client.send("PP;tag1"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kPp, &f));
  ASSERT_EQ(f.frame.command.tag_length, 4);
  scip::AngleModel model{};
  ASSERT_EQ(scip::parse_angle_model(f.param_lines.data(), f.param_lines.size(), &model),
            pasillo::core::Status::kOk);
  EXPECT_EQ(model.amin, 44u);
  EXPECT_EQ(model.amax, 725u);
  EXPECT_EQ(model.afrt, 384u);
  EXPECT_EQ(model.ares, 1024u);
  EXPECT_EQ(model.dmin_mm, 20u);
  EXPECT_EQ(model.dmax_mm, 5600u);
  EXPECT_EQ(model.scan_rpm, 600u);
  EXPECT_NE(std::find(f.params.begin(), f.params.end(), "MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.)"),
            f.params.end());

  ASSERT_TRUE(s.client.send("II"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kIi, &f));
  EXPECT_NE(std::find(f.params.begin(), f.params.end(), "LASR:OFF"), f.params.end());
  EXPECT_NE(std::find(f.params.begin(), f.params.end(), "SBPS:19200[bps]"), f.params.end());

  ASSERT_TRUE(s.client.send("SCIP2.0"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kScip20, &f));
  EXPECT_EQ(status_of(f), "0E");  // already in SCIP 2.0
  EXPECT_EQ(s.client.parser().stats().rejected_total(), 0u);
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, StreamsTheLogScansAndQtStops) {
  Session s;
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.client.send("MS0044072500000"));
  OwnedFrame f;
  ASSERT_TRUE(frame_for(s.client, CommandId::kMs, &f));
  EXPECT_EQ(f.frame.kind, FrameKind::kStatus);
  EXPECT_EQ(status_of(f), "00");

  const auto t0 = std::chrono::steady_clock::now();
  constexpr std::size_t kFrames = 10;
  for (std::size_t k = 0; k < kFrames; ++k) {
    ASSERT_TRUE(s.client.next_frame(&f, 3000)) << "frame " << k;
    ASSERT_EQ(f.frame.kind, FrameKind::kScan);
    EXPECT_EQ(status_of(f), "99");
    EXPECT_EQ(f.frame.command.scans, 0);
    ASSERT_EQ(f.ranges.size(), 682u);
    if (k < 5) {
      EXPECT_EQ(f.ranges, expected_scan(k, 2)) << "scan " << k;
    }
  }
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(elapsed_s, 10.0);  // ~1 s at 100 ms per scan; loose on purpose
  EXPECT_GT(elapsed_s, 0.4);

  // A command mid-stream is answered between frames and the stream goes on.
  ASSERT_TRUE(s.client.send("PP"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kPp, &f));
  ASSERT_TRUE(s.client.next_frame(&f, 3000));
  EXPECT_EQ(f.frame.kind, FrameKind::kScan);

  ASSERT_TRUE(s.client.send("QT"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kQt, &f));
  EXPECT_EQ(status_of(f), "00");
  Event e;
  EXPECT_FALSE(s.client.next_event(&e, 500)) << "data after QT";
  EXPECT_EQ(s.client.parser().stats().rejected_total(), 0u);
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, CountedStreamEndsAndTurnsTheLaserOff) {
  Session s;
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.client.send("MD0044072501103;n"));  // skip 1, 3 scans, 3-character values
  OwnedFrame f;
  ASSERT_TRUE(frame_for(s.client, CommandId::kMd, &f));
  EXPECT_EQ(f.frame.kind, FrameKind::kStatus);
  EXPECT_EQ(f.frame.command.scans, 3);
  for (int remaining = 2; remaining >= 0; --remaining) {
    ASSERT_TRUE(s.client.next_frame(&f, 3000));
    ASSERT_EQ(f.frame.kind, FrameKind::kScan);
    EXPECT_EQ(f.frame.command.scans, remaining);
    EXPECT_EQ(f.frame.command.tag_length, 1);
    EXPECT_EQ(f.frame.encoding_width, 3);
  }
  // Skip 1: the sent scans are log scans 0, 2, 4.
  EXPECT_EQ(f.ranges, expected_scan(4, 3));
  Event e;
  EXPECT_FALSE(s.client.next_event(&e, 400));
  ASSERT_TRUE(s.client.send("II"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kIi, &f));
  EXPECT_NE(std::find(f.params.begin(), f.params.end(), "LASR:OFF"), f.params.end());
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, GetDistanceWithClusterNeedsTheLaser) {
  Session s;
  ASSERT_TRUE(s.connect());
  OwnedFrame f;
  ASSERT_TRUE(s.client.send("GD0044072503"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kGd, &f));
  EXPECT_EQ(status_of(f), "10");  // laser off

  ASSERT_TRUE(s.client.send("BM"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kBm, &f));
  EXPECT_EQ(status_of(f), "00");
  ASSERT_TRUE(s.client.send("BM"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kBm, &f));
  EXPECT_EQ(status_of(f), "02");
  EXPECT_TRUE(scip::is_success(CommandId::kBm, f.frame.status.code));

  ASSERT_TRUE(s.client.send("GD0044072503"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kGd, &f));
  ASSERT_EQ(f.frame.kind, FrameKind::kScan);
  EXPECT_EQ(status_of(f), "00");
  EXPECT_EQ(f.frame.encoding_width, 3);
  ASSERT_EQ(f.ranges.size(), 228u);  // ceil(682 / 3)
  bool matched = false;
  for (std::size_t k = 0; k < 5 && !matched; ++k) {
    matched = f.ranges == cluster_min(expected_scan(k, 3), 3);
  }
  EXPECT_TRUE(matched) << "GD cluster 3 is not the cluster minimum of a first log scan";

  ASSERT_TRUE(s.client.send("GS0384038400"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kGs, &f));
  EXPECT_EQ(f.ranges.size(), 1u);
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, SsChangesTheBaudRate) {
  Session s;
  ASSERT_TRUE(s.connect());
  OwnedFrame f;
  ASSERT_TRUE(s.client.send("SS115200"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kSs, &f));
  EXPECT_EQ(status_of(f), "00");
  std::string error;
  ASSERT_TRUE(s.client.port().set_baud(115200, &error)) << error;
  // The emulator switches the pty after its reply; both ends now agree.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (pasillo::serial::current_baud(s.client.port().fd()) != 115200 &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(pasillo::serial::current_baud(s.client.port().fd()), 115200u);

  ASSERT_TRUE(s.client.send("II"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kIi, &f));
  EXPECT_NE(std::find(f.params.begin(), f.params.end(), "SBPS:115200[bps]"), f.params.end());

  ASSERT_TRUE(s.client.send("SS115200"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kSs, &f));
  EXPECT_EQ(status_of(f), "03");  // already at that rate
  EXPECT_TRUE(scip::is_success(CommandId::kSs, f.frame.status.code));
  ASSERT_TRUE(s.client.send("SS230400"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kSs, &f));
  EXPECT_EQ(status_of(f), "02");  // not a SCIP bit rate
  ASSERT_TRUE(s.client.send("SS038400"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kSs, &f));
  EXPECT_EQ(status_of(f), "04");  // a SCIP rate the URG-04LX does not have
  EXPECT_FALSE(scip::is_success(CommandId::kSs, f.frame.status.code));

  ASSERT_TRUE(s.client.send("VV"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kVv, &f));
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, BadCommandsGetErrorStatuses) {
  Session s;
  ASSERT_TRUE(s.connect());
  // Echoes that the codec parses come back as status frames.
  struct Parsed {
    const char* line;
    CommandId id;
    const char* status;
  };
  for (const Parsed& p : {Parsed{"MS0044080000000", CommandId::kMs, "04"},
                          Parsed{"MS0500010000000", CommandId::kMs, "05"},
                          Parsed{"GD0044990001", CommandId::kGd, "04"}}) {
    OwnedFrame f;
    ASSERT_TRUE(s.client.send(p.line));
    ASSERT_TRUE(frame_for(s.client, p.id, &f)) << p.line;
    EXPECT_EQ(status_of(f), p.status) << p.line;
    EXPECT_FALSE(scip::is_success(p.id, f.frame.status.code));
  }
  // Lines the codec cannot parse: check the raw reply, echo as received.
  struct Raw {
    const char* line;
    const char* status;
  };
  for (const Raw& r :
       {Raw{"XX", "0E"}, Raw{"MS0044", "0C"}, Raw{"MSx044072500000", "01"},
        Raw{"MS0044y72500000", "02"}, Raw{"MS00440725z0000", "03"}, Raw{"MS0044072500-00", "06"},
        Raw{"MS004407250000?", "07"}, Raw{"GD00440725a0", "03"}, Raw{"SS11520x", "01"},
        Raw{"VV;12345678901234567", "0G"}, Raw{"VV;a b", "0H"}}) {
    ASSERT_TRUE(s.client.send(r.line));
    const std::string reply = s.client.raw_reply(3000);
    std::string echo;
    EXPECT_EQ(raw_status(reply, &echo), r.status) << r.line;
    EXPECT_EQ(echo, r.line);
  }
  // The sensor still works.
  OwnedFrame f;
  ASSERT_TRUE(s.client.send("VV"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kVv, &f));
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, CorruptedChecksumsAreRejectedAndTheRestDecodes) {
  Session s({"--corrupt-rate", "0.4", "--seed", "7"});
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.client.send("MS0044072500000"));
  OwnedFrame f;
  ASSERT_TRUE(frame_for(s.client, CommandId::kMs, &f));
  std::size_t good = 0;
  std::size_t bad = 0;
  for (std::size_t k = 0; k < 20; ++k) {
    Event e;
    ASSERT_TRUE(s.client.next_event(&e, 3000)) << "event " << k;
    if (e.good) {
      ASSERT_EQ(e.frame.frame.kind, FrameKind::kScan);
      EXPECT_EQ(e.frame.ranges, expected_scan(k, 2)) << "scan " << k;
      ++good;
    } else {
      EXPECT_EQ(e.rejection.reason, scip::RejectReason::kChecksum);
      EXPECT_EQ(e.rejection.line, scip::LineKind::kData);
      ++bad;
    }
  }
  EXPECT_GT(good, 0u);
  EXPECT_GT(bad, 0u);
  ASSERT_TRUE(s.client.send("QT"));
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, GarbageAndDropsDoNotStopDecoding) {
  Session s({"--garbage-rate", "0.5", "--drop-rate", "0.0005", "--seed", "3"});
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.client.send("MS0044072500000"));
  std::size_t scans = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(8);
  while (scans < 8 && std::chrono::steady_clock::now() < end) {
    OwnedFrame f;
    if (s.client.next_frame(&f, 3000) && f.frame.kind == FrameKind::kScan) ++scans;
  }
  EXPECT_GE(scans, 8u);
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, SigtermExitsCleanlyAndRemovesTheLink) {
  for (int sig : {SIGTERM, SIGINT}) {
    Session s;
    ASSERT_TRUE(s.connect());
    ASSERT_TRUE(s.client.send("MS0044072500000"));
    OwnedFrame f;
    ASSERT_TRUE(s.client.next_frame(&f, 3000));
    EXPECT_EQ(s.process.stop(sig), 0) << s.process.stderr_text();
    EXPECT_FALSE(pasillo::test::path_exists(s.link));
  }
}

TEST(UrgEmulator, HangupClosesTheDevice) {
  Session s({"--hangup-after-s", "0.5"});
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.client.send("MS0044072500000"));
  Event e;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < end && s.client.next_event(&e, 2000)) {
  }
  EXPECT_FALSE(s.client.last_error().empty()) << "no device error after the hang-up";
  EXPECT_EQ(s.process.wait_exit(5000), 0);
  EXPECT_FALSE(pasillo::test::path_exists(s.link));
}

TEST(UrgEmulator, BadOptionsExitTwoWithOneLine) {
  const std::vector<std::vector<std::string>> cases = {
      {"--log", kDat, "--corrupt-rate", "2"},
      {"--log", kDat, "--no-such-option"},
      {"--log", kDat, "--baud", "9600"},
      {"--log", "/nonexistent/scans.dat"},
      {},
  };
  for (const auto& args : cases) {
    TempDir dir;
    EmulatorProcess p(dir, args);
    ASSERT_TRUE(p.started());
    EXPECT_EQ(p.wait_exit(5000), 2);
    const std::string err = p.stderr_text();
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("pasillo-urg-emulator: error: ", 0), 0u) << err;
  }
  TempDir dir;
  EmulatorProcess help(dir, {"--help"});
  EXPECT_EQ(help.wait_exit(5000), 0);
}

TEST(UrgEmulator, RealtimeWirePacesAtTheBaudRate) {
  Session s({"--realtime-wire"});
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.client.send("MS0044072500000"));
  OwnedFrame f;
  ASSERT_TRUE(frame_for(s.client, CommandId::kMs, &f));
  ASSERT_TRUE(s.client.next_frame(&f, 5000));
  // A 1435-byte frame is 0.75 s of wire at 19200 baud: three more cannot come in under 1.5 s.
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(s.client.next_frame(&f, 5000));
    EXPECT_EQ(f.frame.kind, FrameKind::kScan);
    EXPECT_EQ(f.frame.length, 1435u);
  }
  EXPECT_GT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.5);

  ASSERT_TRUE(s.client.send("QT"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kQt, &f, 5000));
  ASSERT_TRUE(s.client.send("SS750000"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kSs, &f, 5000));
  EXPECT_EQ(status_of(f), "00");
  std::string error;
  ASSERT_TRUE(s.client.port().set_baud(750000, &error)) << error;
  ASSERT_TRUE(s.client.send("MS0044072500000"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kMs, &f, 5000));
  const auto t1 = std::chrono::steady_clock::now();
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(s.client.next_frame(&f, 5000));
  // At 750000 baud a frame takes 19 ms: the scan period (100 ms) paces again.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(), 3.0);
  EXPECT_EQ(s.client.parser().stats().rejected_total(), 0u);
  EXPECT_EQ(s.process.stop(), 0);
}

TEST(UrgEmulator, ServesAGivenDevice) {
  TempDir dir;
  pasillo::serial::PseudoTerminal pty;
  std::string error;
  ASSERT_TRUE(pty.open(19200, "", &error)) << error;
  EmulatorProcess p(dir, {"--log", kDat, "--device", pty.slave_path(), "--verbose"});
  ASSERT_TRUE(p.started());
  std::string reply;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  // Ask until the emulator has the device open.
  while (reply.find("VV\n00P\n") == std::string::npos && std::chrono::steady_clock::now() < end) {
    const std::string vv = "VV\n";
    ASSERT_TRUE(pasillo::serial::write_all(pty.master_fd(),
                                           reinterpret_cast<const uint8_t*>(vv.data()), vv.size(),
                                           1000, "master", &error));
    uint8_t buf[1024];
    const long n =
        pasillo::serial::read_some(pty.master_fd(), buf, sizeof(buf), 200, "master", &error);
    ASSERT_GE(n, 0) << error;
    reply.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(n));
  }
  EXPECT_NE(reply.find("VV\n00P\nVEND:"), std::string::npos) << reply;
  EXPECT_EQ(p.stop(), 0);
  EXPECT_NE(p.stderr_text().find("debug: command 'VV' -> 00"), std::string::npos);
}

TEST(UrgEmulator, TimingLogHasOneLinePerScanAtTheScanPeriod) {
  TempDir logs;
  const std::string timing = logs.file("timing.txt");
  Session s({"--scan-period-ms", "20", "--timing-log", timing});
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.client.send("MS0044072500000"));
  OwnedFrame f;
  ASSERT_TRUE(frame_for(s.client, CommandId::kMs, &f));
  constexpr std::size_t kFrames = 25;
  std::vector<uint32_t> stamps_ms;
  std::vector<long long> received_ns;  // CLOCK_MONOTONIC once the frame was parsed
  for (std::size_t k = 0; k < kFrames; ++k) {
    ASSERT_TRUE(s.client.next_frame(&f, 3000)) << "frame " << k;
    ASSERT_EQ(f.frame.kind, FrameKind::kScan);
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    received_ns.push_back(static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec);
    stamps_ms.push_back(f.frame.timestamp_raw);
  }
  ASSERT_TRUE(s.client.send("QT"));
  ASSERT_TRUE(frame_for(s.client, CommandId::kQt, &f));
  EXPECT_EQ(s.process.stop(), 0) << s.process.stderr_text();

  // The sensor clock ticks at the requested period, not at 100 ms.
  std::vector<uint32_t> steps;
  for (std::size_t k = 1; k < kFrames; ++k) steps.push_back(stamps_ms[k] - stamps_ms[k - 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  EXPECT_GE(steps[steps.size() / 2], 19u);
  EXPECT_LE(steps[steps.size() / 2], 22u);

  // Every frame has its line, in order, with a time near the client's reception: the
  // emulator reads the clock just after write() returns, so a client woken by the write may
  // have the frame a little before that time, never long before.
  std::istringstream in(pasillo::test::read_text(timing));
  std::vector<uint32_t> log_ms;
  std::vector<long long> log_ns;
  uint32_t ms = 0;
  long long ns = 0;
  while (in >> ms >> ns) {
    log_ms.push_back(ms);
    log_ns.push_back(ns);
  }
  const auto first = std::find(log_ms.begin(), log_ms.end(), stamps_ms[0]);
  ASSERT_NE(first, log_ms.end()) << "no line for the first frame";
  std::size_t i = static_cast<std::size_t>(first - log_ms.begin());
  ASSERT_GE(log_ms.size(), i + kFrames);
  for (std::size_t k = 0; k < kFrames; ++k, ++i) {
    EXPECT_EQ(log_ms[i], stamps_ms[k]) << "frame " << k;
    EXPECT_LT(log_ns[i] - received_ns[k], 100000000LL) << "frame " << k;
    EXPECT_LT(received_ns[k] - log_ns[i], 1000000000LL) << "frame " << k;
  }
}
