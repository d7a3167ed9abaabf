// The order of the commands the gateway forwards: a rt/yaw_cmd sample whose
// stamp (its scan's time) is older than the newest one forwarded is out of
// order (a hung navigator's backlog after it resumes and takes ownership back,
// samples of two owners interleaved at a handover) and must not reach the
// firmware. Equal stamps pass: a navigator's held copies of one command, two
// navigators' commands for the same scan. Found by the chaos flights
// (docs/RELIABILITY.md). Pure logic on the stamps' wrapping 32-bit milliseconds.
#ifndef PASILLO_GATEWAY_COMMAND_ORDER_HPP
#define PASILLO_GATEWAY_COMMAND_ORDER_HPP

#include <cstdint>

namespace pasillo {
namespace gateway {

/// True when a command stamped `stamp_ms` is more than `max_age_ms` old at `now_ms` (its
/// scan is stale: chaos finding 4); 0 = never. A stamp ahead of the clock is not stale.
inline bool command_is_stale(uint32_t stamp_ms, uint32_t now_ms, uint32_t max_age_ms) {
  if (max_age_ms == 0u) return false;
  const int32_t age_ms = static_cast<int32_t>(now_ms - stamp_ms);
  return age_ms > static_cast<int32_t>(max_age_ms);
}

/// Accepts commands whose stamps never go back.
class CommandOrder {
 public:
  /// True (and remembered) when stamp_ms [ms] is not older than the newest accepted one.
  bool accept(uint32_t stamp_ms) {
    if (has_stamp_ && static_cast<int32_t>(stamp_ms - newest_ms_) < 0) {
      ++rejected_;
      return false;
    }
    has_stamp_ = true;
    newest_ms_ = stamp_ms;
    return true;
  }
  /// Commands refused as out of order so far.
  uint32_t rejected() const { return rejected_; }

 private:
  bool has_stamp_ = false;
  uint32_t newest_ms_ = 0;
  uint32_t rejected_ = 0;
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_COMMAND_ORDER_HPP
