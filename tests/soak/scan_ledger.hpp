// Drop counting of the soak in bounded memory: every scan published is
// pending until a YawCommand with its stamp arrives; a scan still unanswered
// `timeout` after it was sent is a drop. Latencies (write -> command) go into a
// fixed histogram, so an hour costs no more memory than a minute.
#ifndef PASILLO_TESTS_SOAK_SCAN_LEDGER_HPP
#define PASILLO_TESTS_SOAK_SCAN_LEDGER_HPP

#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace pasillo {
namespace soak {

/// The ledger's figures.
struct LedgerCounts {
  uint64_t sent = 0;        ///< scans published
  uint64_t judged = 0;      ///< of them, after the warm-up and retired (answered or dropped)
  uint64_t answered = 0;    ///< judged scans with at least one command
  uint64_t dropped = 0;     ///< judged scans without a command within the timeout
  uint64_t duplicates = 0;  ///< commands beyond the first for one scan (held copies)
  uint64_t unknown = 0;     ///< commands whose stamp is no pending scan (late, or never sent)
  double latency_p50_ms = 0, latency_p99_ms = 0, latency_max_ms = 0;
};

class ScanLedger {
 public:
  /// timeout_ns: how long a scan waits for its command before it is a drop [ns].
  explicit ScanLedger(int64_t timeout_ns);
  /// A scan published with this stamp at monotonic time sent_ns; judged: after the warm-up.
  void sent(int64_t stamp_ns, int64_t sent_ns, bool judged);
  /// A command for the scan of stamp_ns arrived at monotonic time at_ns (any thread).
  void answered(int64_t stamp_ns, int64_t at_ns);
  /// Retires the scans sent before now_ns - timeout (all when `all`).
  void retire(int64_t now_ns, bool all = false);
  LedgerCounts counts() const;

 private:
  struct Pending {
    int64_t stamp_ns;
    int64_t sent_ns;
    bool judged;
    uint32_t commands;
  };
  static constexpr double kBinMs = 0.05;       // histogram bin [ms]
  static constexpr std::size_t kBins = 40000;  // up to 2 s; later ones in the last bin
  void add_latency(double ms);
  double percentile(double q) const;

  const int64_t timeout_ns_;
  mutable std::mutex mutex_;
  std::deque<Pending> pending_;  // in stamp order
  int64_t first_stamp_ns_ = -1;
  LedgerCounts counts_;
  std::vector<uint32_t> histogram_;
  uint64_t latencies_ = 0;
};

}  // namespace soak
}  // namespace pasillo

#endif  // PASILLO_TESTS_SOAK_SCAN_LEDGER_HPP
