// pasillo-firmware-task-costs: measures on this host what each firmware task
// costs per activation, running the app in standalone mode over an in-process
// URG-04LX (core::scip::Responder) that replays a recorded log as SCIP bytes,
// one revolution per scan stamped k*100 ms, and prints the table
// `name,priority,C_ms,T_ms,D_ms,B_ms` that `pasillo rta` reads.
//   C_ms: the longest activation seen (laser: the bytes of one scan; decode,
//         navigation: one scan; xbee: one YawSetpoint frame in + telemetry and
//         NavSummary out); B_ms: the longest gate hold of a lower-priority task.
//   T_ms/D_ms and priorities: the app's own task set (firmware/app/task_set.hpp:
//         laser and xbee every 10 ms, decode and navigation once per scan period,
//         which the laser line sets: 124.6 ms at 115200 baud; deadline-monotonic).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "components/urg_emulator/log_scan_source.hpp"
#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"
#include "core/scip/responder.hpp"
#include "firmware/app/app.hpp"

namespace {

using namespace pasillo;
using namespace pasillo::firmware;
using Clock = std::chrono::steady_clock;

double now_ms_d() {
  return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
}

class SteadyClock : public hal::Clock {
 public:
  uint32_t now_us() override {
    return static_cast<uint32_t>(static_cast<uint64_t>(now_ms_d() * 1000.0));
  }
  uint32_t now_ms() override { return static_cast<uint32_t>(static_cast<uint64_t>(now_ms_d())); }
};

class BufferSci : public hal::SciPort {
 public:
  size_t read(uint8_t* out, size_t capacity) override {
    size_t n = 0;
    while (n < capacity && !rx.empty()) {
      out[n++] = rx.front();
      rx.pop_front();
    }
    return n;
  }
  size_t write(const uint8_t* data, size_t n) override {
    tx.insert(tx.end(), data, data + n);
    return n;
  }
  std::deque<uint8_t> rx;
  std::vector<uint8_t> tx;
};

class NullPwm : public hal::Epwm {
 public:
  void configure(const hal::EpwmSetup&) override {}
  void set_compare_a(uint16_t) override {}
};

// Times gate holds, attributed to the task that is running.
class TimingGate : public hal::Gate {
 public:
  uint32_t enter() override {
    entered_ = now_ms_d();
    return 0u;
  }
  void leave(uint32_t) override {
    const double held = now_ms_d() - entered_;
    if (held > max_hold[running]) max_hold[running] = held;
  }
  int running = 0;  // index into max_hold: 0 laser, 1 decode, 2 navigation, 3 xbee
  double max_hold[4] = {0, 0, 0, 0};

 private:
  double entered_ = 0.0;
};

// The sensor's side of the laser line: replies collected in `out`, the next revolution
// from the recorded log. Every rate is heard (no wire).
class SensorLine : public core::scip::ResponderPort, public core::scip::ResponderScanSource {
 public:
  explicit SensorLine(urg::LogScanSource& source) : source_(source) {}
  void write(const uint8_t* reply, size_t n, const core::scip::ReplyInfo&) override {
    out.insert(out.end(), reply, reply + n);
  }
  void set_baud(uint32_t) override {}
  bool next_scan(uint32_t* raw, size_t count) override {
    std::vector<uint32_t> scan;
    std::string error;
    if (!source_.next_scan(&scan, &error) || scan.size() != count) return false;
    std::copy(scan.begin(), scan.end(), raw);
    return true;
  }
  std::vector<uint8_t> out;

 private:
  urg::LogScanSource& source_;
};

std::vector<uint8_t> setpoint_frame(float yaw) {
  core::link::Message m{};
  m.type = core::link::MessageType::kYawSetpoint;
  m.yaw_setpoint.yaw_rad = yaw;
  uint8_t rf[core::link::kMaxRfPayload];
  size_t rn = 0;
  core::link::encode_message(m, rf, sizeof(rf), &rn);
  core::link::ReceivePacket p{0x0013A20040A1B2C3ull, 0x1234, 0, rf, rn};
  uint8_t data[core::link::kMaxFrameData];
  size_t dn = 0;
  core::link::encode_receive_packet(p, data, sizeof(data), &dn);
  uint8_t out[core::link::kMaxEncodedFrame];
  size_t on = 0;
  core::link::encode_frame(data, dn, core::link::ApiMode::kEscaped, out, sizeof(out), &on);
  return std::vector<uint8_t>(out, out + on);
}

struct Cost {
  double max_ms = 0.0;
  double sum_ms = 0.0;
  int n = 0;
  void add(double ms) {
    if (ms > max_ms) max_ms = ms;
    sum_ms += ms;
    ++n;
  }
  double mean() const { return n > 0 ? sum_ms / n : 0.0; }
};

}  // namespace

int main(int argc, char** argv) {
  std::string log;
  int scans = 200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--log" && i + 1 < argc) {
      log = argv[++i];
    } else if (a == "--scans" && i + 1 < argc) {
      scans = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "pasillo-firmware-task-costs: unknown option '%s' (usage: --log FILE "
                   "[--scans N])\n",
                   a.c_str());
      return 2;
    }
  }
  if (log.empty() || scans <= 0) {
    std::fprintf(stderr, "pasillo-firmware-task-costs: --log FILE is required, --scans N > 0\n");
    return 2;
  }
  std::string error;
  std::unique_ptr<urg::LogScanSource> source = urg::LogScanSource::open(log, &error);
  if (!source) {
    std::fprintf(stderr, "pasillo-firmware-task-costs: %s\n", error.c_str());
    return 2;
  }
  SteadyClock clock;
  BufferSci link;
  BufferSci laser;
  NullPwm pwm;
  TimingGate gate;
  FirmwareConfig config;
  config.mode = core::link::FirmwareMode::kStandalone;
  config.laser.autostart = true;
  std::unique_ptr<App> app(
      new App(config, hal::Hal{&clock, &link, &laser, &pwm, &gate, nullptr, nullptr}));
  if (!app->start().is_ok()) return 1;
  SensorLine line(*source);
  core::scip::ResponderConfig sensor;
  sensor.power_on_baud = config.laser.baud;
  sensor.scan_period_ms = 0u;  // one revolution per scan of the loop below
  core::scip::Responder urg(sensor, line, line);
  for (int i = 0; i < 20 && app->status().laser_state != core::link::LaserStateCode::kSending;
       ++i) {
    app->laser_task();
    urg.receive(laser.tx.data(), laser.tx.size(), 0u);
    laser.tx.clear();
    laser.rx.insert(laser.rx.end(), line.out.begin(), line.out.end());
    line.out.clear();
  }
  app->laser_task();
  if (app->status().laser_state != core::link::LaserStateCode::kSending) {
    std::fprintf(stderr, "pasillo-firmware-task-costs: the SCIP session did not start\n");
    return 1;
  }
  Cost laser_cost, decode_cost, nav_cost, xbee_cost;
  // Bytes an 8N1 line at the laser's rate carries in one laser task period [bytes].
  const size_t bytes_per_laser_period = static_cast<size_t>(
      (static_cast<uint64_t>(config.laser.baud) * kLaserTaskPeriodMs + 10u * 1000u - 1u) /
      (10u * 1000u));
  size_t bytes_total = 0;
  const std::vector<uint8_t> frame = setpoint_frame(0.1f);
  for (int k = 0; k < scans; ++k) {
    const uint32_t sent = urg.stats().scans_sent;
    if (!urg.revolve(static_cast<uint32_t>(k * 100)) || urg.stats().scans_sent == sent) break;
    const std::vector<uint8_t> bytes = line.out;
    line.out.clear();
    const size_t n = bytes.size();
    bytes_total += n;
    gate.running = 0;
    // One laser activation per clock period, with the bytes the line brings in that time.
    for (size_t at = 0; at < n; at += bytes_per_laser_period) {
      const size_t end = std::min(n, at + bytes_per_laser_period);
      laser.rx.insert(laser.rx.end(), bytes.begin() + static_cast<long>(at),
                      bytes.begin() + static_cast<long>(end));
      const double t = now_ms_d();
      app->laser_task();
      laser_cost.add(now_ms_d() - t);
    }
    gate.running = 1;
    double t0 = 0.0;
    t0 = now_ms_d();
    app->decode_task();
    decode_cost.add(now_ms_d() - t0);
    gate.running = 2;
    t0 = now_ms_d();
    app->navigation_task();
    nav_cost.add(now_ms_d() - t0);
    link.rx.insert(link.rx.end(), frame.begin(), frame.end());
    gate.running = 3;
    t0 = now_ms_d();
    app->xbee_task();
    xbee_cost.add(now_ms_d() - t0);
    link.tx.clear();
  }
  if (app->status().scans_navigated == 0) {
    std::fprintf(stderr, "pasillo-firmware-task-costs: no scan was navigated\n");
    return 1;
  }
  const double* h = gate.max_hold;
  std::printf(
      "# pasillo-firmware-task-costs: %d scans of %s on this host; C = max (mean in "
      "brackets): laser %.4f (%.4f) ms per activation = %.3f us/byte, decode %.4f (%.4f), "
      "navigation "
      "%.4f (%.4f), xbee %.4f (%.4f)\n",
      decode_cost.n, log.c_str(), laser_cost.max_ms, laser_cost.mean(),
      1000.0 * laser_cost.sum_ms / static_cast<double>(bytes_total), decode_cost.max_ms,
      decode_cost.mean(), nav_cost.max_ms, nav_cost.mean(), xbee_cost.max_ms, xbee_cost.mean());
  // T, D and priorities are the app's own task set (deadline-monotonic, scan period from
  // the laser line); B of a task = the longest gate hold of a lower-priority one.
  const TaskSet& set = app->task_set();
  const double cost[kTaskCount] = {laser_cost.max_ms, xbee_cost.max_ms, decode_cost.max_ms,
                                   nav_cost.max_ms};
  const int gate_index[kTaskCount] = {0, 3, 1, 2};  // TaskId -> TimingGate::max_hold
  std::printf("# scan period %.3f ms (line-bound), failsafe reaction %.3f ms\n",
              set.scan_period_us / 1000.0, set.failsafe_reaction_us / 1000.0);
  std::printf("name,priority,C_ms,T_ms,D_ms,B_ms\n");
  for (int i = 0; i < kTaskCount; ++i) {
    const TaskTiming& t = set.task[i];
    double blocking = 0.0;
    for (int j = 0; j < kTaskCount; ++j) {
      if (set.task[j].priority < t.priority) blocking = std::max(blocking, h[gate_index[j]]);
    }
    std::printf("%s,%u,%.4f,%.3f,%.3f,%.4f\n", t.name, t.priority, cost[i], t.period_us / 1000.0,
                t.deadline_us / 1000.0, blocking);
  }
  return 0;
}
