// ScanConsumerDiagnostics: the statuses every scan consumer (pasillo-filter,
// pasillo-navigator) publishes: "<node>: scans" (input rate against
// [min_rate_hz, max_rate_hz] with the tolerance, received and lost scans in the
// window) and "<node>: compute time" (p50/p99 over the latest scans against the
// thresholds). The scan callback calls on_scan() and record_compute(): an
// atomic add and one store under a lock, no allocation.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_SCAN_CONSUMER_DIAGNOSTICS_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_SCAN_CONSUMER_DIAGNOSTICS_HPP

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "components/common/dds/node.hpp"
#include "components/common/diagnostics/counter_window.hpp"
#include "components/common/diagnostics/diagnostics_params.hpp"
#include "components/common/diagnostics/diagnostics_publisher.hpp"
#include "components/common/diagnostics/frequency_status.hpp"
#include "components/common/diagnostics/latency_window.hpp"

namespace pasillo {
namespace diagnostics {

/// Scans in and their cost, published with the component's own tasks.
class ScanConsumerDiagnostics {
 public:
  /// Counters the consumer keeps [scans]: received, lost before the reader, rejected.
  struct Counts {
    uint64_t received;
    uint64_t lost;
    uint64_t invalid;
  };
  /// Makes the publisher on `node`; `counts` is read on the publisher's thread.
  ScanConsumerDiagnostics(dds::Node& node, const std::string& node_name,
                          const ScanConsumerDiagnosticsConfig& config,
                          std::function<Counts()> counts);
  ~ScanConsumerDiagnostics();

  /// One scan received (before any check).
  void on_scan() { rate_.tick(); }
  /// Compute time of one scan [us].
  void record_compute(uint32_t us) { compute_.record(us); }
  /// The publisher, to add the component's own tasks before start().
  DiagnosticsPublisher& publisher() { return *publisher_; }
  /// Starts publishing (after the component's tasks are added).
  void start() { publisher_->start(); }
  /// Stops the publisher's thread.
  void stop() { publisher_->stop(); }

 private:
  void scans_task(StatusBuilder& b);
  void compute_task(StatusBuilder& b);

  ScanConsumerDiagnosticsConfig config_;
  std::function<Counts()> counts_;
  FrequencyStatus rate_;
  LatencyWindow compute_;
  CounterWindow received_window_;
  CounterWindow lost_window_;
  CounterWindow invalid_window_;
  std::unique_ptr<DiagnosticsPublisher> publisher_;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_SCAN_CONSUMER_DIAGNOSTICS_HPP
