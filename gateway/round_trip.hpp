// Round-trip time of the link from heartbeat echoes: the firmware answers each
// Heartbeat with echo_ms = the sender_ms it received, so now - echo_ms is the
// round trip on the gateway's own clock.
#ifndef PASILLO_GATEWAY_ROUND_TRIP_HPP
#define PASILLO_GATEWAY_ROUND_TRIP_HPP

#include <cstdint>

namespace pasillo {
namespace gateway {

class RoundTrip {
 public:
  /// Echoes older than this are ignored (not ours, or from before a restart) [ms].
  static constexpr uint32_t kMaxRoundTripMs = 10000;

  /// A heartbeat reply echoing `echo_ms` arrived at `now_ms`; false (ignored) when the echo
  /// is 0 (the peer heard nothing yet), in the future or too old [ms].
  bool on_echo(uint32_t echo_ms, uint32_t now_ms) {
    if (echo_ms == 0) return false;
    const uint32_t rtt = now_ms - echo_ms;
    if (static_cast<int32_t>(rtt) < 0 || rtt > kMaxRoundTripMs) return false;
    last_ms_ = static_cast<double>(rtt);
    sum_ms_ += last_ms_;
    ++samples_;
    return true;
  }
  /// The last round trip [ms]; meaningful when samples() > 0.
  double last_ms() const { return last_ms_; }
  /// The mean round trip [ms]; meaningful when samples() > 0.
  double mean_ms() const { return samples_ == 0 ? 0.0 : sum_ms_ / static_cast<double>(samples_); }
  /// Replies measured.
  uint32_t samples() const { return samples_; }

 private:
  double last_ms_ = 0.0;
  double sum_ms_ = 0.0;
  uint32_t samples_ = 0;
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_ROUND_TRIP_HPP
