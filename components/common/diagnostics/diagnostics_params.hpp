// The thresholds of every component's rt/diagnostics statuses (docs/DIAGNOSTICS.md),
// one struct per component with its parameter table (core/common/params.hpp), read
// from the `diagnostics:` section of the component's YAML file. No DDS here: the
// gateway's DDS-free configuration includes its own section.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_PARAMS_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_PARAMS_HPP

#include "core/common/params.hpp"

namespace pasillo {
namespace diagnostics {

/// pasillo-laser: the scan rate against the one the session's settings give.
struct LaserDiagnosticsConfig {
  float rate_tolerance = 0.1f;    ///< allowed rate error beyond the expected range [-], 0..1
  float window_s = 5.0f;          ///< sliding window of the rate and bad-frame counts [s]
  uint32_t bad_frames_warn = 1u;  ///< rejected frames in the window that warn, 0 = off [frames]
};
/// pasillo-filter and pasillo-navigator: their input scans and compute time.
struct ScanConsumerDiagnosticsConfig {
  float min_rate_hz = 7.0f;     ///< lowest scan rate that is OK, before the tolerance [Hz]
  float max_rate_hz = 11.0f;    ///< highest scan rate that is OK, before the tolerance [Hz]
  float rate_tolerance = 0.1f;  ///< allowed rate error beyond [min, max] [-]
  float window_s = 5.0f;        ///< sliding window of the rates and losses [s]
  float lost_warn = 0.05f;      ///< lost scans per received in the window: WARN [-]
  float lost_error = 0.3f;      ///< lost scans per received in the window: ERROR [-]
  uint32_t compute_p99_warn_us = 20000u;    ///< p99 compute time that warns [us]
  uint32_t compute_p99_error_us = 100000u;  ///< p99 compute time that is an error [us]
};
/// pasillo-gateway: the link and the firmware's telemetry it relays.
struct GatewayDiagnosticsConfig {
  float rtt_warn_ms = 150.0f;   ///< mean heartbeat round trip in the window that warns [ms]
  float rtt_error_ms = 300.0f;  ///< mean heartbeat round trip that is an error [ms]
  float loss_warn = 0.05f;      ///< link loss fraction in the window that warns [-]
  float loss_error = 0.25f;     ///< link loss fraction that is an error [-]
  float window_s = 10.0f;       ///< sliding window of the loss and round trip [s]
};
/// pasillo-sim: the real-time factor (flight time / wall time).
struct SimDiagnosticsConfig {
  float rtf_warn = 0.1f;   ///< |factor - 1| that warns [-]
  float rtf_error = 0.5f;  ///< |factor - 1| that is an error [-]
};

/// Tables of the structs above (key "diagnostics" in each file).
extern const core::ParamTable kLaserDiagnosticsParams;
extern const core::ParamTable kScanConsumerDiagnosticsParams;
extern const core::ParamTable kGatewayDiagnosticsParams;
extern const core::ParamTable kSimDiagnosticsParams;

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_DIAGNOSTICS_PARAMS_HPP
