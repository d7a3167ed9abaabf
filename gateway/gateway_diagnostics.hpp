// GatewayDiagnostics: pasillo-gateway's rt/diagnostics tasks (docs/DIAGNOSTICS.md)
// over copies of what it publishes anyway: rt/link_status ("gateway: link":
// connection, heartbeat round trip and link loss in the window, XBee retries;
// "gateway: signing": rejected messages; "gateway: deadline": the deadline
// alarm) and the firmware's rt/firmware_telemetry it relays ("gateway:
// firmware": pulse, failsafe, trips). The link thread hands copies over; the
// publisher's thread judges them.
#ifndef PASILLO_GATEWAY_GATEWAY_DIAGNOSTICS_HPP
#define PASILLO_GATEWAY_GATEWAY_DIAGNOSTICS_HPP

#include <memory>
#include <mutex>
#include <string>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/counter_window.hpp"
#include "components/common/diagnostics/diagnostics_params.hpp"
#include "components/common/diagnostics/diagnostics_publisher.hpp"
#include "pasillo/msg/FirmwareTelemetry.h"
#include "pasillo/msg/LinkStatus.h"

namespace pasillo {
namespace gateway {

/// The link loss of one window, worst of three measures [-].
struct LinkLoss {
  double heartbeats = 0.0;  ///< heartbeats without a reply / heartbeats sent
  double attempts = 0.0;    ///< XBee transmissions that failed / attempts (retries included)
  double telemetry = 0.0;   ///< firmware messages missed / expected (sequence gaps)
  /// The worst of the three.
  double worst() const;
};

class GatewayDiagnostics {
 public:
  /// Makes the publisher on `node` and starts it.
  GatewayDiagnostics(dds::Node& node, const std::string& node_name, const std::string& device,
                     const diagnostics::GatewayDiagnosticsConfig& config);
  ~GatewayDiagnostics();
  /// A copy of the rt/link_status just published (link thread).
  void on_link_status(const pasillo::msg::LinkStatus& status);
  /// A copy of the rt/firmware_telemetry just published (link thread).
  void on_telemetry(const pasillo::msg::FirmwareTelemetry& telemetry);
  /// Stops the publisher's thread.
  void stop() { publisher_->stop(); }

 private:
  void link_task(diagnostics::StatusBuilder& b);
  void signing_task(diagnostics::StatusBuilder& b);
  void deadline_task(diagnostics::StatusBuilder& b);
  void firmware_task(diagnostics::StatusBuilder& b);

  diagnostics::GatewayDiagnosticsConfig config_;
  std::mutex mutex_;
  bool have_status_ = false;
  pasillo::msg::LinkStatus status_;
  bool have_telemetry_ = false;
  pasillo::msg::FirmwareTelemetry telemetry_;
  double telemetry_at_s_ = 0.0;
  // Windows over the counters (publisher thread only).
  diagnostics::CounterWindow heartbeats_sent_, rtt_samples_, rtt_sum_us_, attempts_, failures_,
      telemetry_received_, telemetry_gaps_, signing_rejected_, deadline_alarms_, trips_;
  std::unique_ptr<diagnostics::DiagnosticsPublisher> publisher_;
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_GATEWAY_DIAGNOSTICS_HPP
