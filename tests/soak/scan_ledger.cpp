// The soak's drop ledger.
#include "tests/soak/scan_ledger.hpp"

#include <algorithm>
#include <cmath>

namespace pasillo {
namespace soak {

ScanLedger::ScanLedger(int64_t timeout_ns) : timeout_ns_(timeout_ns), histogram_(kBins, 0u) {}

void ScanLedger::sent(int64_t stamp_ns, int64_t sent_ns, bool judged) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (first_stamp_ns_ < 0) first_stamp_ns_ = stamp_ns;
  pending_.push_back(Pending{stamp_ns, sent_ns, judged, 0u});
  ++counts_.sent;
}

void ScanLedger::answered(int64_t stamp_ns, int64_t at_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (first_stamp_ns_ < 0 || stamp_ns < first_stamp_ns_) return;  // before the stream
  const auto it =
      std::lower_bound(pending_.begin(), pending_.end(), stamp_ns,
                       [](const Pending& p, int64_t stamp) { return p.stamp_ns < stamp; });
  if (it == pending_.end() || it->stamp_ns != stamp_ns) {
    ++counts_.unknown;
    return;
  }
  if (it->commands++ > 0) {
    ++counts_.duplicates;
    return;
  }
  if (it->judged) add_latency(1e-6 * static_cast<double>(at_ns - it->sent_ns));
}

void ScanLedger::retire(int64_t now_ns, bool all) {
  std::lock_guard<std::mutex> lock(mutex_);
  while (!pending_.empty() && (all || pending_.front().sent_ns < now_ns - timeout_ns_)) {
    const Pending& p = pending_.front();
    if (p.judged) {
      ++counts_.judged;
      ++(p.commands > 0 ? counts_.answered : counts_.dropped);
    }
    pending_.pop_front();
  }
}

void ScanLedger::add_latency(double ms) {
  const auto bin = static_cast<std::size_t>(std::max(ms, 0.0) / kBinMs);
  ++histogram_[std::min(bin, kBins - 1)];
  ++latencies_;
  counts_.latency_max_ms = std::max(counts_.latency_max_ms, ms);
}

double ScanLedger::percentile(double q) const {
  if (latencies_ == 0) return 0.0;
  const auto rank =
      static_cast<uint64_t>(std::max(1.0, std::ceil(q * static_cast<double>(latencies_))));
  uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += histogram_[i];
    if (seen >= rank) return (static_cast<double>(i) + 1.0) * kBinMs;  // the bin's upper edge
  }
  return static_cast<double>(kBins) * kBinMs;
}

LedgerCounts ScanLedger::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  LedgerCounts c = counts_;
  c.latency_p50_ms = percentile(0.5);
  c.latency_p99_ms = percentile(0.99);
  return c;
}

}  // namespace soak
}  // namespace pasillo
