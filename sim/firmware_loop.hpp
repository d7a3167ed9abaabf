// The firmware app itself as the closed loop's navigator: firmware::App in
// standalone mode on a virtual-time HAL, its laser SCI wired to a simulated
// URG-04LX (core::scip::Responder: its own SCIP session, handshake to MS stream), its
// own median filter and navigator (core::ScanPipeline), its yaw ePWM read as
// the pulse the vehicle flies. The link SCI is a sink (telemetry is dropped).
#ifndef PASILLO_SIM_FIRMWARE_LOOP_HPP
#define PASILLO_SIM_FIRMWARE_LOOP_HPP

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/nav/navigator.hpp"
#include "firmware/app/app.hpp"
#include "firmware/app/firmware_config.hpp"
#include "sim/pulse_epwm.hpp"

namespace pasillo {
namespace sim {

/// The firmware's configuration for a flight with the host's tuned navigator and
/// filter: base (PWM, failsafe, link, laser) with mode standalone, laser autostart,
/// the MS steps of the sensor, median = filter and nav = navigator (the full config).
firmware::FirmwareConfig standalone_firmware_config(const firmware::FirmwareConfig& base,
                                                    const core::NavigatorConfig& navigator,
                                                    const core::MedianFilterConfig& filter,
                                                    uint16_t start_step, uint16_t end_step);

/// The app, its simulated board and sensor, in virtual time.
class FirmwareNavigator {
 public:
  /// config must validate and be in standalone mode; throws std::invalid_argument otherwise.
  explicit FirmwareNavigator(const firmware::FirmwareConfig& config);
  ~FirmwareNavigator();
  FirmwareNavigator(const FirmwareNavigator&) = delete;
  FirmwareNavigator& operator=(const FirmwareNavigator&) = delete;

  /// Runs the app (1 ms ticks) until the laser streams, at most timeout_ms [ms] of
  /// virtual time; false if it did not (the session's error is in laser_state()).
  bool connect(uint32_t timeout_ms);
  /// The sensor makes one revolution (raw values per step, start..end) stamped sensor_ms and
  /// streams it (values the encoding cannot carry as 0, no return); the app runs
  /// until it has navigated it (at most 50 ms virtual). False if the sensor was not
  /// streaming or the app did not navigate it.
  bool scan(const std::vector<uint32_t>& raw, uint32_t sensor_ms);
  /// Advances the app's clock by dt_ms, stepping it every millisecond.
  void advance(uint32_t dt_ms);
  /// Pulse width on the yaw channel now [us].
  double pulse_us() const { return pwm_->pulse_us(); }
  /// The app's last navigation (yaw set-point, situation).
  const core::NavResult& last_navigation() const { return app_->last_navigation(); }
  /// The app's status (laser state, failsafe flags, counters).
  firmware::AppStatus status() { return app_->status(); }
  /// Virtual time of the app [ms].
  uint32_t now_ms() const;

 private:
  struct Board;
  void tick();

  std::unique_ptr<Board> board_;
  std::unique_ptr<PulseEpwm> pwm_;
  std::unique_ptr<firmware::App> app_;
};

}  // namespace sim
}  // namespace pasillo

#endif  // PASILLO_SIM_FIRMWARE_LOOP_HPP
