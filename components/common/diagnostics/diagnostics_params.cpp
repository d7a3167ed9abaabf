// Parameter tables of the diagnostics thresholds (see diagnostics_params.hpp).
#include "components/common/diagnostics/diagnostics_params.hpp"

#include <stddef.h>

namespace pasillo {
namespace diagnostics {
namespace {

using core::closed;
using core::counts;
using core::open_closed;
using core::param;

core::ConfigCheck consumer_rules(const void* object) {
  const auto& c = *static_cast<const ScanConsumerDiagnosticsConfig*>(object);
  if (c.min_rate_hz > c.max_rate_hz)
    return core::ConfigCheck::fail("min_rate_hz", "above max_rate_hz");
  if (c.lost_warn > c.lost_error) return core::ConfigCheck::fail("lost_warn", "above lost_error");
  if (c.compute_p99_warn_us > c.compute_p99_error_us)
    return core::ConfigCheck::fail("compute_p99_warn_us", "above compute_p99_error_us");
  return core::ConfigCheck::ok();
}
core::ConfigCheck gateway_rules(const void* object) {
  const auto& c = *static_cast<const GatewayDiagnosticsConfig*>(object);
  if (c.rtt_warn_ms > c.rtt_error_ms)
    return core::ConfigCheck::fail("rtt_warn_ms", "above rtt_error_ms");
  if (c.loss_warn > c.loss_error) return core::ConfigCheck::fail("loss_warn", "above loss_error");
  return core::ConfigCheck::ok();
}
core::ConfigCheck sim_rules(const void* object) {
  const auto& c = *static_cast<const SimDiagnosticsConfig*>(object);
  if (c.rtf_warn > c.rtf_error) return core::ConfigCheck::fail("rtf_warn", "above rtf_error");
  return core::ConfigCheck::ok();
}

const core::ParamEntry kLaserEntries[] = {
    param(PASILLO_PARAM_SLOT(LaserDiagnosticsConfig, rate_tolerance), "", closed(0.0f, 1.0f),
          "scan rate: allowed error beyond the rate the session's settings give (line and motor)"),
    param(PASILLO_PARAM_SLOT(LaserDiagnosticsConfig, window_s), "s", closed(1.0f, 60.0f),
          "sliding window of the scan rate and the bad frames"),
    param(PASILLO_PARAM_SLOT(LaserDiagnosticsConfig, bad_frames_warn), "frames", counts(0u, 1000u),
          "rejected frames in the window that make `laser: frames` WARN", "0 = off"),
};
const core::ParamEntry kConsumerEntries[] = {
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, min_rate_hz), "Hz",
          closed(0.0f, 100.0f), "input scan rate: lowest that is OK (before the tolerance)"),
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, max_rate_hz), "Hz",
          closed(0.1f, 100.0f), "input scan rate: highest that is OK (before the tolerance)"),
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, rate_tolerance), "", closed(0.0f, 1.0f),
          "input scan rate: allowed error beyond [min_rate_hz, max_rate_hz]"),
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, window_s), "s", closed(1.0f, 60.0f),
          "sliding window of the rate and the lost scans"),
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, lost_warn), "", closed(0.0f, 1.0f),
          "lost / received scans in the window that WARN"),
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, lost_error), "", closed(0.0f, 1.0f),
          "lost / received scans in the window that are an ERROR"),
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, compute_p99_warn_us), "us",
          counts(1u, 10000000u), "p99 compute time per scan that WARNs"),
    param(PASILLO_PARAM_SLOT(ScanConsumerDiagnosticsConfig, compute_p99_error_us), "us",
          counts(1u, 10000000u), "p99 compute time per scan that is an ERROR"),
};
const core::ParamEntry kGatewayEntries[] = {
    param(PASILLO_PARAM_SLOT(GatewayDiagnosticsConfig, rtt_warn_ms), "ms",
          open_closed(0.0f, 10000.0f), "mean heartbeat round trip in the window that WARNs"),
    param(PASILLO_PARAM_SLOT(GatewayDiagnosticsConfig, rtt_error_ms), "ms",
          open_closed(0.0f, 10000.0f), "mean heartbeat round trip that is an ERROR"),
    param(PASILLO_PARAM_SLOT(GatewayDiagnosticsConfig, loss_warn), "", closed(0.0f, 1.0f),
          "link loss in the window (worst of heartbeats unanswered, XBee attempts failed, "
          "telemetry gaps) that WARNs"),
    param(PASILLO_PARAM_SLOT(GatewayDiagnosticsConfig, loss_error), "", closed(0.0f, 1.0f),
          "link loss in the window that is an ERROR"),
    param(PASILLO_PARAM_SLOT(GatewayDiagnosticsConfig, window_s), "s", closed(2.0f, 120.0f),
          "sliding window of the loss and the round trip"),
};
const core::ParamEntry kSimEntries[] = {
    param(PASILLO_PARAM_SLOT(SimDiagnosticsConfig, rtf_warn), "", closed(0.0f, 10.0f),
          "|real-time factor - 1| that WARNs"),
    param(PASILLO_PARAM_SLOT(SimDiagnosticsConfig, rtf_error), "", closed(0.0f, 10.0f),
          "|real-time factor - 1| that is an ERROR"),
};

template <size_t N>
constexpr size_t count_of(const core::ParamEntry (&)[N]) {
  return N;
}

}  // namespace

const core::ParamTable kLaserDiagnosticsParams = {"LaserDiagnosticsConfig", kLaserEntries,
                                                  count_of(kLaserEntries), nullptr};
const core::ParamTable kScanConsumerDiagnosticsParams = {
    "ScanConsumerDiagnosticsConfig", kConsumerEntries, count_of(kConsumerEntries), consumer_rules};
const core::ParamTable kGatewayDiagnosticsParams = {"GatewayDiagnosticsConfig", kGatewayEntries,
                                                    count_of(kGatewayEntries), gateway_rules};
const core::ParamTable kSimDiagnosticsParams = {"SimDiagnosticsConfig", kSimEntries,
                                                count_of(kSimEntries), sim_rules};

}  // namespace diagnostics
}  // namespace pasillo
