// The firmware's link UART in a chaos flight: the pty port behind a fault
// injector (bursts of corrupted, dropped or duplicated bytes, or silence, both
// ways) and a tap that decodes every set-point the firmware receives after the
// injection, for the ChaosMonitor.
#ifndef PASILLO_COMPONENTS_SIM_LINK_FAULTS_HPP
#define PASILLO_COMPONENTS_SIM_LINK_FAULTS_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "core/link/messages.hpp"
#include "core/link/xbee_frame.hpp"
#include "firmware/hal/hal.hpp"

namespace pasillo {
namespace simproc {

/// What the injector does to the bytes now.
enum class LinkFault : uint8_t {
  kNone,
  kCorrupt,    ///< one bit flipped in 2 % of the bytes
  kDrop,       ///< 5 % of the bytes lost
  kDuplicate,  ///< 30 % of the chunks read sent twice (the copy right after)
  kSilence,    ///< nothing passes, either way
};

/// Counters [bytes / events].
struct LinkFaultStats {
  uint64_t corrupted = 0;
  uint64_t dropped = 0;
  uint64_t duplicated = 0;
  uint64_t silenced = 0;
};

/// A SciPort over another one, with the injection and the set-point tap.
class FaultyLinkPort : public firmware::hal::SciPort {
 public:
  /// Receives every valid set-point message the firmware gets (after injection).
  using SetpointTap = std::function<void(const core::link::Message&)>;

  /// inner must outlive this object; seed: the injection's random stream.
  FaultyLinkPort(firmware::hal::SciPort& inner, uint64_t seed, SetpointTap tap);
  virtual ~FaultyLinkPort() {}

  size_t read(uint8_t* out, size_t capacity) override;
  size_t write(const uint8_t* data, size_t n) override;
  bool set_baud(uint32_t baud) override { return inner_.set_baud(baud); }

  /// Switches the injection (kNone: bytes pass untouched).
  void set_fault(LinkFault fault) { fault_ = fault; }
  LinkFault fault() const { return fault_; }
  const LinkFaultStats& stats() const { return stats_; }

 private:
  size_t spoil(uint8_t* bytes, size_t n);  // corrupt / drop in place; bytes kept
  void observe(const uint8_t* bytes, size_t n);

  firmware::hal::SciPort& inner_;
  std::mt19937_64 rng_;
  SetpointTap tap_;
  LinkFault fault_ = LinkFault::kNone;
  LinkFaultStats stats_;
  std::vector<uint8_t> replay_;  // duplicated bytes still to deliver
  core::link::FrameParser parser_;
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_LINK_FAULTS_HPP
