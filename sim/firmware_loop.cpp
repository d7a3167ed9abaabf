// FirmwareNavigator: the virtual board (clock, laser SCI to a core::scip::Responder
// whose revolutions the simulator drives, link sink) and the app's task loop in 1 ms ticks.
#include "sim/firmware_loop.hpp"

#include <algorithm>
#include <deque>
#include <stdexcept>

#include "core/scip/responder.hpp"

namespace pasillo {
namespace sim {

namespace {

class VirtualClock : public firmware::hal::Clock {
 public:
  uint32_t now_us() override { return static_cast<uint32_t>(us_); }
  uint32_t now_ms() override { return static_cast<uint32_t>(us_ / 1000u); }
  void advance_ms(uint32_t ms) { us_ += static_cast<uint64_t>(ms) * 1000u; }
  uint32_t ms() const { return static_cast<uint32_t>(us_ / 1000u); }

 private:
  uint64_t us_ = 0;
};

// The sensor's side of the laser line: its replies wait in `out` for the app to read;
// the scan of the next revolution is the simulator's. Every rate is heard (no wire).
class SensorLine : public core::scip::ResponderPort, public core::scip::ResponderScanSource {
 public:
  void write(const uint8_t* reply, size_t n, const core::scip::ReplyInfo&) override {
    out.insert(out.end(), reply, reply + n);
  }
  void set_baud(uint32_t) override {}
  bool next_scan(uint32_t* raw, size_t count) override {
    if (next.size() != count) return false;
    std::copy(next.begin(), next.end(), raw);
    return true;
  }
  std::deque<uint8_t> out;
  std::vector<uint32_t> next;  // raw values of the next revolution, one per step
};

// The simulated URG-04LX: at the firmware's operating rate from the start, revolutions when
// the simulator has a scan, steps as the firmware's MS command asks.
core::scip::ResponderConfig sensor_config(const firmware::FirmwareConfig& config) {
  core::scip::ResponderConfig c;
  c.power_on_baud = config.laser.baud;
  c.scan_period_ms = 0u;
  c.first_step = config.laser.start_step;
  c.last_step = config.laser.end_step;
  c.serial = "H0000000(simulated)";
  return c;
}

// The laser SCI: what the app writes goes to the sensor, what the sensor sends is read.
class LaserSci : public firmware::hal::SciPort {
 public:
  LaserSci(core::scip::Responder& urg, SensorLine& line, VirtualClock& clock)
      : urg_(urg), line_(line), clock_(clock) {}
  size_t read(uint8_t* out, size_t capacity) override {
    size_t n = 0;
    for (; n < capacity && !line_.out.empty(); ++n) {
      out[n] = line_.out.front();
      line_.out.pop_front();
    }
    return n;
  }
  size_t write(const uint8_t* data, size_t n) override {
    urg_.receive(data, n, clock_.ms());
    return n;
  }

 private:
  core::scip::Responder& urg_;
  SensorLine& line_;
  VirtualClock& clock_;
};

// The link SCI: nothing arrives, everything sent is dropped.
class SinkSci : public firmware::hal::SciPort {
 public:
  size_t read(uint8_t*, size_t) override { return 0; }
  size_t write(const uint8_t*, size_t n) override { return n; }
};

}  // namespace

struct FirmwareNavigator::Board {
  explicit Board(const firmware::FirmwareConfig& config)
      : urg(sensor_config(config), line, line), laser(urg, line, clock) {}
  VirtualClock clock;
  SensorLine line;
  core::scip::Responder urg;
  LaserSci laser;
  SinkSci link;
};

firmware::FirmwareConfig standalone_firmware_config(const firmware::FirmwareConfig& base,
                                                    const core::NavigatorConfig& navigator,
                                                    const core::MedianFilterConfig& filter,
                                                    uint16_t start_step, uint16_t end_step) {
  firmware::FirmwareConfig c = base;
  c.mode = core::link::FirmwareMode::kStandalone;
  c.laser.autostart = true;
  c.laser.start_step = start_step;
  c.laser.end_step = end_step;
  c.median = filter;
  c.nav = navigator;
  return c;
}

FirmwareNavigator::FirmwareNavigator(const firmware::FirmwareConfig& config)
    : board_(new Board(config)) {
  if (config.mode != core::link::FirmwareMode::kStandalone) {
    throw std::invalid_argument("firmware config: mode must be standalone");
  }
  const core::ConfigCheck sensor = sensor_config(config).validate();
  if (!sensor.is_ok()) {
    throw std::invalid_argument(std::string("firmware config: laser: ") + sensor.field + ": " +
                                sensor.reason);
  }
  firmware::PwmTiming timing{};
  if (firmware::compute_pwm_timing(config.pwm.sysclkout_hz, config.pwm.frequency_hz, &timing) !=
      core::Status::kOk) {
    throw std::invalid_argument("firmware config: pwm.frequency_hz: no ePWM prescaler fits");
  }
  pwm_.reset(new PulseEpwm(timing, config.pwm.neutral_us));
  const firmware::hal::Hal hal{&board_->clock, &board_->link, &board_->laser, pwm_.get(),
                               nullptr,        nullptr,       nullptr};
  app_.reset(new firmware::App(config, hal));
  const core::ConfigCheck check = app_->start();
  if (!check.is_ok()) {
    throw std::invalid_argument(std::string("firmware config: ") + check.field + ": " +
                                check.reason);
  }
}

FirmwareNavigator::~FirmwareNavigator() = default;

uint32_t FirmwareNavigator::now_ms() const {
  return board_->clock.ms();
}

void FirmwareNavigator::tick() {
  board_->clock.advance_ms(1u);
  app_->step();
}

bool FirmwareNavigator::connect(uint32_t timeout_ms) {
  for (uint32_t t = 0; t < timeout_ms; ++t) {
    tick();
    if (board_->urg.streaming() &&
        app_->status().laser_state == core::link::LaserStateCode::kSending) {
      return true;
    }
  }
  return false;
}

bool FirmwareNavigator::scan(const std::vector<uint32_t>& raw, uint32_t sensor_ms) {
  if (!board_->urg.streaming()) return false;
  const uint32_t sent = board_->urg.stats().scans_sent;
  board_->line.next = raw;
  if (!board_->urg.revolve(sensor_ms) || board_->urg.stats().scans_sent == sent) return false;
  const uint32_t before = app_->status().scans_navigated;
  app_->step();  // the scan's bytes are all there: reception, decode, navigation in one pass
  for (int i = 0; i < 50 && app_->status().scans_navigated == before; ++i) tick();
  return app_->status().scans_navigated != before;
}

void FirmwareNavigator::advance(uint32_t dt_ms) {
  for (uint32_t i = 0; i < dt_ms; ++i) tick();
}

}  // namespace sim
}  // namespace pasillo
