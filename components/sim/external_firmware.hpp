// The yaw pulse of a firmware outside the simulator: the Cortex-M4 image in
// qemu (scripts/firmware_qemu.sh --debug-log FILE) reports every pulse
// change as a "pwm ... pulse_us=N ... failsafe=0|1" line; this follows the
// file as it grows (it may appear after the simulator starts) and holds the
// last pulse and failsafe flag. With it the vehicle flies the external
// firmware's pulse, not the in-process app's.
#ifndef PASILLO_COMPONENTS_SIM_EXTERNAL_FIRMWARE_HPP
#define PASILLO_COMPONENTS_SIM_EXTERNAL_FIRMWARE_HPP

#include <cstdint>
#include <cstdio>
#include <string>

namespace pasillo {
namespace simproc {

class ExternalFirmwarePulse {
 public:
  ExternalFirmwarePulse(std::string path, uint16_t neutral_us)
      : path_(std::move(path)), pulse_us_(neutral_us) {}
  ~ExternalFirmwarePulse();
  ExternalFirmwarePulse(const ExternalFirmwarePulse&) = delete;
  ExternalFirmwarePulse& operator=(const ExternalFirmwarePulse&) = delete;

  /// Reads the lines appended since the last call (opens the file once it exists).
  void poll();
  uint16_t pulse_us() const { return pulse_us_; }
  /// True until a report without the failsafe flag (the firmware drives a set-point).
  bool failsafe() const { return failsafe_; }
  /// Pulse reports read.
  uint64_t reports() const { return reports_; }
  /// Failsafe entries the firmware counted (its last report's trips=).
  uint32_t trips() const { return trips_; }

 private:
  void parse(const std::string& line);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::string partial_;
  uint16_t pulse_us_;
  bool failsafe_ = true;
  uint64_t reports_ = 0;
  uint32_t trips_ = 0;
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_EXTERNAL_FIRMWARE_HPP
