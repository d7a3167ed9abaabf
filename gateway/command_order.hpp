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
