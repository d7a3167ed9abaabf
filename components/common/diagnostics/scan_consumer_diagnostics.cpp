// ScanConsumerDiagnostics (see scan_consumer_diagnostics.hpp).
#include "components/common/diagnostics/scan_consumer_diagnostics.hpp"

#include <chrono>
#include <cstdio>

namespace pasillo {
namespace diagnostics {

namespace {
double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
FrequencyExpectation expectation(const ScanConsumerDiagnosticsConfig& c) {
  FrequencyExpectation e;
  e.min_hz = c.min_rate_hz;
  e.max_hz = c.max_rate_hz;
  e.tolerance = c.rate_tolerance;
  e.window_s = c.window_s;
  return e;
}
}  // namespace

ScanConsumerDiagnostics::ScanConsumerDiagnostics(dds::Node& node, const std::string& node_name,
                                                 const ScanConsumerDiagnosticsConfig& config,
                                                 std::function<Counts()> counts)
    : config_(config),
      counts_(std::move(counts)),
      rate_(expectation(config)),
      received_window_(config.window_s),
      lost_window_(config.window_s),
      invalid_window_(config.window_s) {
  publisher_ = std::make_unique<DiagnosticsPublisher>(node, node_name, host_name());
  publisher_->add("scans", [this](StatusBuilder& b) { scans_task(b); });
  publisher_->add("compute time", [this](StatusBuilder& b) { compute_task(b); });
}

ScanConsumerDiagnostics::~ScanConsumerDiagnostics() {
  publisher_->stop();
}

void ScanConsumerDiagnostics::scans_task(StatusBuilder& b) {
  const double now = steady_s();
  const Counts c = counts_();
  rate_.run(now, &b);
  const uint64_t received = received_window_.update(now, c.received);
  const uint64_t lost = lost_window_.update(now, c.lost);
  const uint64_t invalid = invalid_window_.update(now, c.invalid);
  const double sent = static_cast<double>(received + lost);
  const double lost_fraction = sent > 0.0 ? static_cast<double>(lost) / sent : 0.0;
  char text[96];
  std::snprintf(text, sizeof text, "%.0f %% of the scans lost", lost_fraction * 100.0);
  if (lost_fraction >= config_.lost_error && lost > 0) {
    b.merge(Level::kError, text);
  } else if (lost_fraction >= config_.lost_warn && lost > 0) {
    b.merge(Level::kWarn, text);
  }
  if (invalid > 0) {
    std::snprintf(text, sizeof text, "%llu scans rejected",
                  static_cast<unsigned long long>(invalid));
    b.merge(Level::kWarn, text);
  }
  b.add("received", c.received);
  b.add("lost", c.lost);
  b.add("rejected", c.invalid);
  b.add("lost_fraction_in_window", lost_fraction, 3);
}

void ScanConsumerDiagnostics::compute_task(StatusBuilder& b) {
  const LatencyPercentiles p = compute_.percentiles();
  char text[96];
  if (p.samples == 0) {
    b.summary(Level::kOk, "no scan yet");
  } else {
    std::snprintf(text, sizeof text, "p50 %u us, p99 %u us", p.p50_us, p.p99_us);
    if (p.p99_us >= config_.compute_p99_error_us) {
      b.summary(Level::kError, std::string("too slow: ") + text);
    } else if (p.p99_us >= config_.compute_p99_warn_us) {
      b.summary(Level::kWarn, std::string("slow: ") + text);
    } else {
      b.summary(Level::kOk, text);
    }
  }
  b.add("samples", static_cast<uint64_t>(p.samples));
  b.add("p50_us", static_cast<uint64_t>(p.p50_us));
  b.add("p99_us", static_cast<uint64_t>(p.p99_us));
  b.add("max_us", static_cast<uint64_t>(p.max_us));
  b.add("p99_warn_us", static_cast<uint64_t>(config_.compute_p99_warn_us));
  b.add("p99_error_us", static_cast<uint64_t>(config_.compute_p99_error_us));
}

}  // namespace diagnostics
}  // namespace pasillo
