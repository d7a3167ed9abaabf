// The order of the commands the gateway forwards: a rt/yaw_cmd sample whose
// stamp (its scan's time) is older than the newest one forwarded is out of
// order (a hung navigator's backlog after it resumes and takes ownership back,
// samples of two owners interleaved at a handover) and must not reach the
// firmware. An equal stamp passes only from the writer the stamp was taken
// from (a navigator's held copies of one command): two navigators' commands
// for one scan differ, and a new reader (a restarted gateway) takes one sample
// of each before exclusive ownership settles. Found by the chaos flights
// (docs/RELIABILITY.md findings 1 and 5). Pure logic on the stamps' wrapping
// 32-bit milliseconds and opaque writer identities.
#ifndef PASILLO_GATEWAY_COMMAND_ORDER_HPP
#define PASILLO_GATEWAY_COMMAND_ORDER_HPP

#include <array>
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

/// The identity of a DDS writer (its 16-byte publication handle, the writer's GUID).
using WriterId = std::array<uint8_t, 16>;

/// Why CommandOrder refused a command.
enum class OrderCheck {
  kAccepted,            ///< newer than anything forwarded, or a copy from the same writer
  kOutOfOrder,          ///< older than the newest stamp forwarded
  kSameScanOtherWriter  ///< the newest stamp again, from another writer
};

/// The log name of an OrderCheck ("accepted", "out_of_order", "same_scan_other_writer").
inline const char* order_check_name(OrderCheck check) {
  switch (check) {
    case OrderCheck::kAccepted: return "accepted";
    case OrderCheck::kOutOfOrder: return "out_of_order";
    case OrderCheck::kSameScanOtherWriter: return "same_scan_other_writer";
  }
  return "unknown";
}

/// Accepts commands whose stamps never go back, and one writer's commands per stamp.
class CommandOrder {
 public:
  /// kAccepted (and remembered) when stamp_ms [ms] is newer than the newest accepted one, or
  /// equal to it and from the writer that stamp was accepted from.
  OrderCheck accept(uint32_t stamp_ms, const WriterId& writer) {
    if (has_stamp_) {
      const int32_t ahead = static_cast<int32_t>(stamp_ms - newest_ms_);
      if (ahead < 0) return refuse(OrderCheck::kOutOfOrder);
      if (ahead == 0 && writer != newest_writer_) return refuse(OrderCheck::kSameScanOtherWriter);
    }
    has_stamp_ = true;
    newest_ms_ = stamp_ms;
    newest_writer_ = writer;
    return OrderCheck::kAccepted;
  }
  /// Commands refused so far, for either reason.
  uint32_t rejected() const { return rejected_; }

 private:
  OrderCheck refuse(OrderCheck why) {
    ++rejected_;
    return why;
  }

  bool has_stamp_ = false;
  uint32_t newest_ms_ = 0;
  WriterId newest_writer_{};
  uint32_t rejected_ = 0;
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_COMMAND_ORDER_HPP
