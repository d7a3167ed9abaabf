// What the soak reads from DDS: every rt/yaw_cmd into the drop ledger, the
// gateway's rt/link_status and the firmware's rt/firmware_telemetry over the
// judged window, and (domain B) the laser driver's rt/scan.
#ifndef PASILLO_TESTS_SOAK_CHAIN_WATCH_HPP
#define PASILLO_TESTS_SOAK_CHAIN_WATCH_HPP

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "components/common/dds/node.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/soak/scan_ledger.hpp"

namespace pasillo {
namespace soak {

/// CLOCK_MONOTONIC and CLOCK_REALTIME [ns].
int64_t mono_ns();
int64_t real_ns();

/// The link and firmware counters at one moment (the latest samples).
struct LinkSnapshot {
  bool have_status = false, have_telemetry = false;
  uint32_t gateway_commands = 0;     ///< LinkStatus.commands_received
  uint32_t deadline_alarms = 0;      ///< LinkStatus.deadline_alarms
  uint32_t neutral_sent = 0;         ///< LinkStatus.neutral_sent
  uint32_t gateway_frames_bad = 0;   ///< LinkStatus.frames_bad + messages_bad
  uint32_t watchdog_trips = 0;       ///< FirmwareTelemetry.watchdog_trips
  uint32_t firmware_frames_bad = 0;  ///< FirmwareTelemetry.frames_bad
  uint32_t telemetry_gaps = 0;       ///< FirmwareTelemetry.sequence_gaps (every message type)
};

/// Counts while the judged window is open.
struct WindowCounts {
  uint64_t telemetry = 0, failsafe = 0, statuses = 0, disconnected = 0;
  uint64_t laser_scans = 0;
  double laser_max_gap_s = 0.0;  ///< [s] longest time without a laser scan
};

class ChainWatch {
 public:
  /// The soak's participant on `domain` (its rt/scan writer too) and, when laser_domain >= 0,
  /// one on laser_domain reading the laser driver's rt/scan.
  ChainWatch(int domain, int laser_domain, const std::string& profiles_dir, ScanLedger* ledger);
  ~ChainWatch();

  dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* scan_writer() { return scan_writer_; }
  uint64_t commands() const { return commands_.load(); }
  LinkSnapshot snapshot() const;
  /// Opens (true) or closes the judged window.
  void set_window(bool open);
  WindowCounts window() const;
  /// Ends both participants (before the children stop, so none waits for this one).
  void close();

 private:
  ScanLedger* ledger_;
  std::unique_ptr<dds::Node> node_, laser_node_;
  dds::Writer<sensor_msgs::msg::LaserScanPubSubType>* scan_writer_ = nullptr;
  std::atomic<uint64_t> commands_{0};
  std::atomic<bool> window_open_{false};
  mutable std::mutex mutex_;
  LinkSnapshot last_;
  WindowCounts window_;
  int64_t last_laser_ns_ = 0;
};

}  // namespace soak
}  // namespace pasillo

#endif  // PASILLO_TESTS_SOAK_CHAIN_WATCH_HPP
