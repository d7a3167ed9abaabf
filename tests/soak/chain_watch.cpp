// The soak's DDS readers.
#include "tests/soak/chain_watch.hpp"

#include <time.h>

#include <algorithm>

namespace pasillo {
namespace soak {
namespace {

namespace fdds = eprosima::fastdds::dds;

int64_t clock_ns(clockid_t clock) {
  timespec ts{};
  ::clock_gettime(clock, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

std::unique_ptr<dds::Node> make_node(const char* name, int domain, const std::string& profiles) {
  dds::NodeOptions options;
  options.name = name;
  options.profiles_dir = profiles;
  options.domain_id = domain;
  return std::make_unique<dds::Node>(options);
}

}  // namespace

int64_t mono_ns() {
  return clock_ns(CLOCK_MONOTONIC);
}
int64_t real_ns() {
  return clock_ns(CLOCK_REALTIME);
}

ChainWatch::ChainWatch(int domain, int laser_domain, const std::string& profiles_dir,
                       ScanLedger* ledger)
    : ledger_(ledger) {
  node_ = make_node("soak", domain, profiles_dir);
  scan_writer_ =
      node_->make_writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan", "sensor_data");
  node_->make_reader<pasillo::msg::YawCommandPubSubType>(
      "rt/yaw_cmd", "yaw_cmd", [this](const pasillo::msg::YawCommand& m, const fdds::SampleInfo&) {
        ++commands_;
        ledger_->answered(
            static_cast<int64_t>(m.stamp().sec()) * 1000000000LL + m.stamp().nanosec(), mono_ns());
      });
  node_->make_reader<pasillo::msg::LinkStatusPubSubType>(
      "rt/link_status", "telemetry",
      [this](const pasillo::msg::LinkStatus& m, const fdds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        last_.have_status = true;
        last_.gateway_commands = m.commands_received();
        last_.deadline_alarms = m.deadline_alarms();
        last_.neutral_sent = m.neutral_sent();
        last_.gateway_frames_bad = m.frames_bad() + m.messages_bad();
        if (window_open_) {
          ++window_.statuses;
          if (!m.connected()) ++window_.disconnected;
        }
      });
  node_->make_reader<pasillo::msg::FirmwareTelemetryPubSubType>(
      "rt/firmware_telemetry", "telemetry",
      [this](const pasillo::msg::FirmwareTelemetry& m, const fdds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        last_.have_telemetry = true;
        last_.watchdog_trips = m.watchdog_trips();
        last_.firmware_frames_bad = m.frames_bad();
        last_.telemetry_gaps = m.sequence_gaps();
        if (window_open_) {
          ++window_.telemetry;
          if (m.failsafe()) ++window_.failsafe;
        }
      });
  if (laser_domain >= 0) {
    laser_node_ = make_node("soak-laser", laser_domain, profiles_dir);
    laser_node_->make_reader<sensor_msgs::msg::LaserScanPubSubType>(
        "rt/scan", "sensor_data",
        [this](const sensor_msgs::msg::LaserScan&, const fdds::SampleInfo&) {
          const int64_t now = mono_ns();
          std::lock_guard<std::mutex> lock(mutex_);
          if (!window_open_) return;
          ++window_.laser_scans;
          window_.laser_max_gap_s =
              std::max(window_.laser_max_gap_s, 1e-9 * static_cast<double>(now - last_laser_ns_));
          last_laser_ns_ = now;
        });
  }
}

ChainWatch::~ChainWatch() {
  close();
}

LinkSnapshot ChainWatch::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_;
}

void ChainWatch::set_window(bool open) {
  const int64_t now = mono_ns();
  std::lock_guard<std::mutex> lock(mutex_);
  if (open) last_laser_ns_ = now;
  if (!open && window_open_ && laser_node_) {  // the silence since the last scan counts too
    window_.laser_max_gap_s =
        std::max(window_.laser_max_gap_s, 1e-9 * static_cast<double>(now - last_laser_ns_));
  }
  window_open_ = open;
}

WindowCounts ChainWatch::window() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return window_;
}

void ChainWatch::close() {
  laser_node_.reset();
  node_.reset();
}

}  // namespace soak
}  // namespace pasillo
