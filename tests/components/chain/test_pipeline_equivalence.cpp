// One pipeline, every host (issue 12 item 2): the same scans - the real
// URG-04LX log exp1.dat and a simulated flight - through `pasillo nav offline`
// (the reference), the process chain pasillo-urg-emulator -> pasillo-laser ->
// pasillo-filter -> pasillo-navigator over loopback DDS, pasillo-firmware-host
// in standalone mode on ptys with the emulator, and the simulator's closed loop
// (in process, and the firmware app itself in its loop), with the yaw set-point
// compared scan by scan. Scans are matched by the emulator's timing log (the
// sensor timestamp of every reply, in order), the navigator's sequence number
// and the time stamps; the reference runs on the same scans with the same sensor
// stamps, written as a BreezySLAM .dat log.
//
// Bit-identical everywhere except the DDS chain: pasillo-laser stamps a scan
// with the sensor time plus a host-clock offset that it tracks (a lower
// envelope that creeps by 20 us per scan), so the navigator's interval, rounded
// to the sensor's milliseconds, is off by 1 ms on the scans where the rounded
// offset moves. Only the yaw rate limit uses dt, so such a scan changes the
// set-point by at most max_rate_rad_s * 1 ms while the limit is active; the test
// bounds every difference by max_rate_rad_s times the summed interval errors of
// the run (measured from the stamps) and prints how many scans are bit-identical.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "components/urg_emulator/log_scan_source.hpp"
#include "core/nav/navigator.hpp"
#include "core/nav/scan_interval.hpp"
#include "firmware/app/app.hpp"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sim/batch_runner.hpp"
#include "sim/closed_loop.hpp"
#include "sim/firmware_loop.hpp"
#include "tests/firmware/host_peer.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace {

using Scans = std::vector<std::vector<uint32_t>>;

const std::string kExp1 =
    std::string(PASILLO_SHARED_DIR) + "/data/real/urg04lx-breezyslam/exp1.dat";
constexpr size_t kScans = 300;  // scans compared per host and log (30 s at 10 Hz)

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "equivalence-" + std::to_string(getpid()) + "-" + name;
}

// The scans the emulator sends for `log`, in order (values beyond the 2-character
// encoding are no return, as the emulator's MS replies).
Scans emulator_scans(const std::string& log, size_t n) {
  std::string error;
  auto source = urg::LogScanSource::open(log, &error);
  EXPECT_TRUE(source != nullptr) << error;
  Scans scans;
  for (size_t i = 0; source && i < n; ++i) {
    std::vector<uint32_t> raw;
    EXPECT_TRUE(source->next_scan(&raw, &error)) << error;
    for (auto& v : raw) {
      if (v > 4095u) v = 0u;
    }
    scans.push_back(raw);
  }
  return scans;
}

// A BreezySLAM .dat log: stamp [us], 23 unused fields, 682 values [mm], one trailing field.
void write_dat(const std::string& path, const Scans& scans, const std::vector<int64_t>& stamps_ms) {
  std::ofstream out(path);
  for (size_t k = 0; k < scans.size(); ++k) {
    out << stamps_ms[k] * 1000;
    for (int i = 0; i < 23; ++i) out << " 0";
    for (uint32_t v : scans[k]) out << ' ' << v;
    out << " 0\n";
  }
}

// The emulator's sensor timestamps, one per scan reply [ms].
std::vector<int64_t> read_timing_log(const std::string& path) {
  std::ifstream in(path);
  std::vector<int64_t> stamps;
  long long ms = 0, ns = 0;
  while (in >> ms >> ns) stamps.push_back(ms);
  return stamps;
}

// `pasillo nav offline` (nd, K = 2, core defaults) on a log: the yaw of every scan.
std::vector<float> nav_offline(const std::string& dat) {
  kit::ChildProcess p({PASILLO_CLI, "nav", "offline", dat, "--format", "csv"});
  const auto code = p.wait_exit(120.0);
  EXPECT_TRUE(code.has_value() && *code == 0) << p.stderr_text();
  std::istringstream rows(p.stdout_text());
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "index,stamp_s,yaw_rad,situation,compute_us");
  std::vector<float> yaw;
  while (std::getline(rows, line)) {
    const size_t a = line.find(',');
    const size_t b = line.find(',', a + 1);
    yaw.push_back(std::strtof(line.substr(b + 1).c_str(), nullptr));
  }
  return yaw;
}

// The reference for a host run: nav offline on the given replies (in order) with the run's
// stamps.
std::vector<float> reference(const Scans& all, const std::vector<size_t>& replies,
                             const std::vector<int64_t>& stamps, const std::string& name) {
  const std::string dat = temp_path(name + ".dat");
  Scans scans;
  std::vector<int64_t> s;
  for (size_t k : replies) {
    if (k >= stamps.size() || k >= all.size()) break;
    scans.push_back(all[k]);
    s.push_back(stamps[k]);
  }
  write_dat(dat, scans, s);
  std::vector<float> yaw = nav_offline(dat);
  std::remove(dat.c_str());
  return yaw;
}

std::vector<size_t> first_replies(size_t first, size_t count) {
  std::vector<size_t> r;
  for (size_t k = 0; k < count; ++k) r.push_back(first + k);
  return r;
}

struct Comparison {
  size_t compared = 0;
  size_t identical = 0;
  double max_diff = 0.0;
};

// ---- The DDS chain -----------------------------------------------------------

struct ChainRun {
  std::vector<pasillo::msg::YawCommand> commands;
  std::vector<int64_t> sensor_ms;  // per emulator reply
};

ChainRun run_chain(const std::string& log, size_t n) {
  kit::ShmGuard shm;
  ChainRun run;
  kit::LoopbackDomain domain("equivalence");
  auto yaw = domain.sample<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  const std::string pty = temp_path("chain-urg");
  const std::string timing = temp_path("chain-timing");
  kit::ChildProcess emulator(
      {PASILLO_URG_EMULATOR, "--log", log, "--pty-link", pty, "--timing-log", timing},
      domain.env());
  EXPECT_TRUE(kit::wait_until([&] { return ::access(pty.c_str(), F_OK) == 0; }, 10.0));
  kit::ChildProcess navigator({PASILLO_NAVIGATOR, "--id", "equivalence"}, domain.env());
  kit::ChildProcess filter({PASILLO_FILTER}, domain.env());
  kit::ChildProcess laser({PASILLO_LASER, "--port", pty}, domain.env());
  EXPECT_TRUE(yaw->wait_for(n, 0.1 * static_cast<double>(n) * 2.0 + 30.0))
      << navigator.stderr_text() << laser.stderr_text();
  EXPECT_EQ(laser.terminate(), 0);
  EXPECT_EQ(filter.terminate(), 0);
  EXPECT_EQ(navigator.terminate(), 0);
  EXPECT_TRUE(emulator.terminate(10.0).has_value());
  run.commands = yaw->samples();
  run.sensor_ms = read_timing_log(timing);
  std::remove(timing.c_str());
  return run;
}

int64_t ms_of(const pasillo::msg::YawCommand& c) {
  return core::stamp_ms(c.stamp().sec(), c.stamp().nanosec());
}

// The emulator reply of every navigator sequence number from 0 to the last command's, by
// time: pasillo-laser's stamp is the sensor time plus a host offset that moves by
// milliseconds at most, so with the offset of the best-fitting first reply every command's
// stamp lies within a few ms of its reply's sensor time (replies are ~100 ms apart). A scan
// lost upstream of the navigator is skipped (the navigator never saw it); sequences the
// test's reader missed are the replies between their neighbours'. Empty when mapped, else
// why not (ambiguous), with the figures that decided it.
std::string map_chain(const ChainRun& run, std::vector<size_t>* replies_of_seq) {
  const auto& cmds = run.commands;
  const auto& sensor = run.sensor_ms;
  if (cmds.empty() || sensor.empty()) return "no commands or no replies";
  auto nearest = [&](int64_t t, int64_t* residual) {
    size_t best = 0;
    int64_t r = INT64_MAX;
    for (size_t j = 0; j < sensor.size(); ++j) {
      const int64_t d = std::llabs(t - sensor[j]);
      if (d < r) {
        r = d;
        best = j;
      }
    }
    *residual = r;
    return best;
  };
  size_t best_score = 0;
  int64_t offset = 0;
  for (size_t j0 = 0; j0 < sensor.size() && j0 < 100; ++j0) {
    const int64_t o = ms_of(cmds.front()) - sensor[j0];
    size_t score = 0;
    for (const auto& c : cmds) {
      int64_t r = 0;
      nearest(ms_of(c) - o, &r);
      score += r <= 5 ? 1u : 0u;
    }
    if (score > best_score) {
      best_score = score;
      offset = o;
    }
  }
  std::vector<size_t> reply(cmds.size());
  for (size_t i = 0; i < cmds.size(); ++i) {
    int64_t r = 0;
    reply[i] = nearest(ms_of(cmds[i]) - offset, &r);
    const std::string where =
        "command " + std::to_string(i) + " of " + std::to_string(cmds.size()) + " (sequence " +
        std::to_string(cmds[i].sequence_number()) + ", offset " + std::to_string(offset) +
        " ms, score " + std::to_string(best_score) + "): ";
    if (r > 20)
      return where + "residual " + std::to_string(r) + " ms to reply " + std::to_string(reply[i]);
    if (i > 0 && reply[i] <= reply[i - 1]) {
      return where + "reply " + std::to_string(reply[i]) + " not after " +
             std::to_string(reply[i - 1]);
    }
  }
  const uint32_t last_seq = cmds.back().sequence_number();
  replies_of_seq->assign(last_seq + 1u, SIZE_MAX);
  // Before the first command the reader saw: the replies just before (no loss assumed there).
  const uint32_t q0 = cmds.front().sequence_number();
  if (reply[0] < q0)
    return "first reply " + std::to_string(reply[0]) + " < sequence " + std::to_string(q0);
  for (uint32_t q = 0; q < q0; ++q) (*replies_of_seq)[q] = reply[0] - (q0 - q);
  for (size_t i = 0; i < cmds.size(); ++i) {
    (*replies_of_seq)[cmds[i].sequence_number()] = reply[i];
    if (i == 0) continue;
    const uint32_t gap = cmds[i].sequence_number() - cmds[i - 1].sequence_number();
    if (gap > 1) {
      if (reply[i] - reply[i - 1] != gap) {  // which scans the navigator saw is unclear
        return "sequences " + std::to_string(cmds[i - 1].sequence_number()) + " -> " +
               std::to_string(cmds[i].sequence_number()) + " span replies " +
               std::to_string(reply[i - 1]) + " -> " + std::to_string(reply[i]);
      }
      for (uint32_t g = 1; g < gap; ++g) {
        (*replies_of_seq)[cmds[i - 1].sequence_number() + g] = reply[i - 1] + g;
      }
    }
  }
  return "";
}

void check_chain(const std::string& log, const std::string& name) {
  // A run whose commands cannot be matched to the emulator's replies without doubt (which
  // scans a gap lost is unclear) is flown again, at most twice, and said so; the comparison
  // itself is never loosened. Seen once in about ten runs of the suite (root cause open).
  ChainRun run;
  std::vector<size_t> replies;
  bool mapped = false;
  for (int attempt = 1; attempt <= 3 && !mapped; ++attempt) {
    run = run_chain(log, kScans);
    ASSERT_GE(run.commands.size(), kScans);
    replies.clear();
    const std::string why = map_chain(run, &replies);
    mapped = why.empty();
    if (!mapped) {
      std::printf("%s, navigator process: run %d not matched to the emulator's replies: %s\n",
                  name.c_str(), attempt, why.c_str());
    }
  }
  ASSERT_TRUE(mapped) << "commands do not match the emulator's replies";
  const Scans all = emulator_scans(log, run.sensor_ms.size());
  const std::vector<float> want = reference(all, replies, run.sensor_ms, name + "-chain");
  ASSERT_EQ(want.size(), replies.size());
  size_t skipped = 0;
  for (size_t q = 1; q < replies.size(); ++q) skipped += replies[q] - replies[q - 1] - 1u;
  // The bound: max_rate times the summed interval errors (navigator's ms vs the sensor's).
  const core::NavigatorConfig nav;
  Comparison cmp;
  double dt_error_s = 0.0;
  int64_t previous_ms = -1;
  uint32_t previous_seq = 0;
  for (const auto& c : run.commands) {
    const size_t k = c.sequence_number();
    ASSERT_LT(k, want.size());
    const int64_t ms = core::stamp_ms(c.stamp().sec(), c.stamp().nanosec());
    if (previous_ms >= 0 && k == previous_seq + 1) {
      const int64_t sensor = run.sensor_ms[replies[k]] - run.sensor_ms[replies[k - 1]];
      dt_error_s += 1e-3 * static_cast<double>(std::llabs((ms - previous_ms) - sensor));
    }
    previous_ms = ms;
    previous_seq = c.sequence_number();
    const double diff = std::fabs(static_cast<double>(c.yaw_rad()) - want[k]);
    ++cmp.compared;
    cmp.identical += c.yaw_rad() == want[k] ? 1u : 0u;
    cmp.max_diff = std::max(cmp.max_diff, diff);
  }
  const double bound =
      static_cast<double>(nav.yaw.max_rate_rad_s) * dt_error_s + 1e-6;  // + float rounding
  std::printf(
      "%s, navigator process: %zu scans compared (from reply %zu, %zu lost upstream), %zu "
      "bit-identical, max |dyaw| %.3g rad, interval errors %.3f s in all, bound %.3g rad\n",
      name.c_str(), cmp.compared, replies.front(), skipped, cmp.identical, cmp.max_diff, dt_error_s,
      bound);
  EXPECT_LE(cmp.max_diff, bound);
}

// ---- The firmware host in standalone mode ------------------------------------

void check_firmware_host(const std::string& log, const std::string& name) {
  firmware::test::GroundPeer ground;
  std::string error;
  ASSERT_TRUE(ground.open(&error)) << error;
  const std::string pty = temp_path("fw-urg");
  const std::string timing = temp_path("fw-timing");
  const std::string pwm = temp_path("fw-pwm.csv");
  std::vector<core::link::NavSummary> summaries;
  std::vector<int64_t> sensor_ms;
  {
    kit::ChildProcess emulator(
        {PASILLO_URG_EMULATOR, "--log", log, "--pty-link", pty, "--timing-log", timing});
    ASSERT_TRUE(kit::wait_until([&] { return ::access(pty.c_str(), F_OK) == 0; }, 10.0));
    kit::ChildProcess host({PASILLO_FIRMWARE_HOST, "--link", ground.device(), "--laser", pty,
                            "--pwm-log", pwm, "--mode", "standalone"});
    ground.write(firmware::test::frame_message(
        firmware::test::make_laser_command(core::link::LaserAction::kInit)));
    ground.write(firmware::test::frame_message(
        firmware::test::make_laser_command(core::link::LaserAction::kStart)));
    kit::wait_until(
        [&] {
          for (const auto& m : ground.read_messages()) {
            if (m.type == core::link::MessageType::kNavSummary) summaries.push_back(m.nav_summary);
          }
          return summaries.size() >= kScans;
        },
        0.1 * kScans * 2.0 + 30.0);
    EXPECT_EQ(host.terminate(), 0) << host.stderr_text();
    EXPECT_TRUE(emulator.terminate(10.0).has_value());
  }
  sensor_ms = read_timing_log(timing);
  std::remove(timing.c_str());
  std::remove(pwm.c_str());
  ASSERT_GE(summaries.size(), kScans);
  const Scans all = emulator_scans(log, sensor_ms.size());
  const std::vector<float> want =
      reference(all, first_replies(0, sensor_ms.size()), sensor_ms, name + "-firmware");
  ASSERT_GE(want.size(), summaries.size());
  Comparison cmp;
  for (size_t k = 0; k < summaries.size(); ++k) {
    ++cmp.compared;
    cmp.identical += summaries[k].yaw_rad == want[k] ? 1u : 0u;
    cmp.max_diff = std::max(cmp.max_diff, std::fabs(static_cast<double>(summaries[k].yaw_rad) -
                                                    static_cast<double>(want[k])));
  }
  std::printf("%s, firmware host (standalone): %zu scans compared, %zu bit-identical\n",
              name.c_str(), cmp.compared, cmp.identical);
  EXPECT_EQ(cmp.identical, cmp.compared) << "max |dyaw| " << cmp.max_diff;
}

// ---- The simulated flight ----------------------------------------------------

// A gallery flight of the closed loop, its scans and set-points recorded.
std::vector<sim::ScanRecord> simulated_flight(const std::string& family, uint64_t seed) {
  const sim::ScenarioFamily f =
      sim::ScenarioFamily::load(std::string(PASILLO_SIM_SCENARIO_DIR) + "/" + family + ".yaml");
  sim::LoopConfig config;  // core defaults, as every host here
  std::vector<sim::ScanRecord> scans;
  sim::run_closed_loop(f.instantiate(seed), config, seed, nullptr, &scans);
  return scans;
}

class Equivalence : public ::testing::Test {};

TEST_F(Equivalence, RealLogThroughTheNavigatorProcessChain) {
  check_chain(kExp1, "exp1");
}

TEST_F(Equivalence, RealLogThroughTheFirmwareHostStandalone) {
  check_firmware_host(kExp1, "exp1");
}

TEST_F(Equivalence, SimulatedFlightThroughEveryHost) {
  const std::vector<sim::ScanRecord> flight = simulated_flight("two_obstacles", 2);
  ASSERT_GE(flight.size(), 50u);
  Scans scans;
  std::vector<int64_t> stamps;
  for (const auto& r : flight) {
    scans.push_back(r.raw_mm);
    stamps.push_back(r.sensor_ms);
  }
  // The closed loop against nav offline on its own scans and stamps: bit for bit.
  const std::string dat = temp_path("flight.dat");
  write_dat(dat, scans, stamps);
  const std::vector<float> want = nav_offline(dat);
  ASSERT_EQ(want.size(), flight.size());
  size_t identical = 0, turning = 0;
  for (size_t k = 0; k < flight.size(); ++k) {
    identical += flight[k].yaw_rad == want[k] ? 1u : 0u;
    turning += std::fabs(want[k]) > 0.05f ? 1u : 0u;
  }
  EXPECT_EQ(identical, flight.size());
  EXPECT_GT(turning, 0u);  // the flight does steer
  // The firmware app itself (its SCIP session, filter, navigator) on the same bytes.
  sim::FirmwareNavigator app(sim::standalone_firmware_config(
      firmware::FirmwareConfig(), core::NavigatorConfig(), core::MedianFilterConfig(), 44, 725));
  ASSERT_TRUE(app.connect(10000u));
  size_t app_identical = 0;
  for (size_t k = 0; k < flight.size(); ++k) {
    ASSERT_TRUE(app.scan(flight[k].raw_mm, static_cast<uint32_t>(flight[k].sensor_ms))) << k;
    app_identical += app.last_navigation().yaw_rad == want[k] ? 1u : 0u;
    app.advance(99u);
  }
  EXPECT_EQ(app_identical, flight.size());
  std::printf(
      "simulated flight (two_obstacles seed 2): %zu scans, closed loop %zu and firmware app %zu "
      "bit-identical to nav offline, %zu turning\n",
      flight.size(), identical, app_identical, turning);
  // The recorded flight replayed by the emulator through the chain and the firmware host.
  check_chain(dat, "flight");
  check_firmware_host(dat, "flight");
  std::remove(dat.c_str());
}

}  // namespace
}  // namespace pasillo
