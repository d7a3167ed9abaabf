// The firmware's link UART in a chaos flight: the pty port behind a fault
// injector (bursts of corrupted, dropped or duplicated bytes, or silence, both
// ways; or an attacker who jams the gateway and replays what it sent two
// seconds earlier) and a tap that decodes every set-point the firmware receives
// after the injection and may act on (on a signed link: authentic and fresh, by
// the firmware's own LinkSigner rules), for the ChaosMonitor.
#ifndef PASILLO_COMPONENTS_SIM_LINK_FAULTS_HPP
#define PASILLO_COMPONENTS_SIM_LINK_FAULTS_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <random>
#include <vector>

#include "core/link/message_signing.hpp"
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
  kReplay,     ///< the gateway jammed; its bytes of kReplayDelayMs earlier replayed instead
};

/// How far back a kReplay attacker replays the gateway's bytes [ms].
constexpr uint32_t kReplayDelayMs = 2000u;

/// Counters [bytes / events].
struct LinkFaultStats {
  uint64_t corrupted = 0;
  uint64_t dropped = 0;
  uint64_t duplicated = 0;
  uint64_t silenced = 0;
  uint64_t replayed = 0;           ///< bytes of old traffic delivered instead of the live ones
  uint64_t setpoints_refused = 0;  ///< set-points the firmware may not act on (signing)
};

/// A SciPort over another one, with the injection and the set-point tap.
class FaultyLinkPort : public firmware::hal::SciPort {
 public:
  /// Receives every valid set-point message the firmware gets (after injection).
  using SetpointTap = std::function<void(const core::link::Message&)>;

  /// inner must outlive this object; seed: the injection's random stream; signing: the
  /// firmware's (the tap passes only what its LinkSigner would accept).
  FaultyLinkPort(firmware::hal::SciPort& inner, uint64_t seed, SetpointTap tap,
                 const core::link::SigningConfig& signing = core::link::SigningConfig{});
  virtual ~FaultyLinkPort() {}

  size_t read(uint8_t* out, size_t capacity) override;
  size_t write(const uint8_t* data, size_t n) override;
  bool set_baud(uint32_t baud) override { return inner_.set_baud(baud); }

  /// Switches the injection (kNone: bytes pass untouched).
  void set_fault(LinkFault fault);
  LinkFault fault() const { return fault_; }
  const LinkFaultStats& stats() const { return stats_; }

 private:
  /// Bytes read from the gateway at a time [ms on the steady clock].
  struct Heard {
    uint32_t at_ms;
    std::vector<uint8_t> bytes;
  };

  size_t spoil(uint8_t* bytes, size_t n);  // corrupt / drop in place; bytes kept
  void observe(const uint8_t* bytes, size_t n);
  void remember(const uint8_t* bytes, size_t n, uint32_t now_ms);  // the attacker listens
  size_t replay(uint8_t* out, size_t capacity, uint32_t now_ms);   // and replays, paced

  firmware::hal::SciPort& inner_;
  std::mt19937_64 rng_;
  SetpointTap tap_;
  LinkFault fault_ = LinkFault::kNone;
  LinkFaultStats stats_;
  std::vector<uint8_t> duplicate_;  // duplicated bytes still to deliver
  core::link::FrameParser parser_;
  core::link::LinkSigner signer_;  // the firmware's acceptance rules, for the tap
  std::deque<Heard> heard_;        // the last kReplayDelayMs + 1 s of the gateway's bytes
  std::deque<Heard> replaying_;    // kReplay: what is still to be replayed
  uint32_t replay_start_ms_ = 0;   // kReplay: when the attack began
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_LINK_FAULTS_HPP
