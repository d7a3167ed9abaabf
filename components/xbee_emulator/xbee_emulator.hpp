// pasillo-xbee-emulator: two virtual XBee radios (XbeeRadio), A and B, each on
// its own pseudo-terminal, joined by a virtual RF channel that can drop packets
// (--loss, seeded): a lost unicast is reported to the sender with Transmit
// Status 0x21 (no network ACK), a lost broadcast vanishes silently (status
// 0x00, as a real radio cannot tell). With a rogue link, a third radio R on its
// own pty shares the channel: a promiscuous sniffer that hears every packet of
// A and B, and whose transmissions reach them as any radio's would (the
// injection attack of docs/LINK.md "Signing").
#ifndef PASILLO_COMPONENTS_XBEE_EMULATOR_XBEE_EMULATOR_HPP
#define PASILLO_COMPONENTS_XBEE_EMULATOR_XBEE_EMULATOR_HPP

#include <chrono>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "components/common/serial/pseudo_terminal.hpp"
#include "components/xbee_emulator/xbee_radio.hpp"

namespace pasillo {
namespace xbee {

struct XbeeEmulatorOptions {
  std::string a_link;      ///< symlink made to radio A's pty; empty: none
  std::string b_link;      ///< symlink made to radio B's pty; empty: none
  bool rogue = false;      ///< a third radio R on the channel
  std::string rogue_link;  ///< symlink made to radio R's pty; empty: none
  RadioConfig a;           ///< radio A's settings
  RadioConfig b;           ///< radio B's settings
  RadioConfig r;           ///< radio R's settings (promiscuous)
  uint32_t baud = 115200;  ///< pty rate as the clients see it [bit/s]
  double loss = 0.0;       ///< probability that an RF packet is lost [0..1]
  uint64_t seed = 1;       ///< seed of the loss draws
  bool verbose = false;    ///< one line per RF packet on stderr
};

/// Counters of the RF channel [packets].
struct AirStats {
  uint32_t packets = 0;    ///< transmissions attempted
  uint32_t lost = 0;       ///< dropped on purpose (--loss)
  uint32_t delivered = 0;  ///< heard by the other radio
  uint32_t unheard = 0;    ///< not for the other radio (address, PAN or channel differ)
};

class XbeeEmulator {
 public:
  explicit XbeeEmulator(XbeeEmulatorOptions options);
  /// Creates both ptys and their links; one-line *error.
  bool open(std::string* error);
  /// Serves until `stop_fd` becomes readable (0) or an I/O error (1, one line on stderr).
  int run(int stop_fd);
  /// Radios on the channel: 2, or 3 with the rogue.
  int radio_count() const { return count_; }
  /// The path clients open for radio 0 (A), 1 (B) or 2 (R).
  const std::string& client_path(int radio) const { return ptys_[radio].client_path(); }
  const XbeeRadio& radio(int index) const { return *radios_[index]; }
  const AirStats& air() const { return air_; }
  /// One line of every counter, for the log at exit.
  std::string stats_line() const;

 private:
  uint8_t transmit(int from, const RfPacket& packet);
  bool flush(int index, std::string* error);
  uint32_t now_ms() const;

  XbeeEmulatorOptions options_;
  std::mt19937_64 rng_;
  std::chrono::steady_clock::time_point start_;
  static constexpr int kMaxRadios = 3;
  int count_ = 2;
  serial::PseudoTerminal ptys_[kMaxRadios];
  std::unique_ptr<XbeeRadio> radios_[kMaxRadios];
  std::vector<uint8_t> out_[kMaxRadios];
  uint32_t overflowed_[kMaxRadios] = {0, 0, 0};
  AirStats air_;
};

}  // namespace xbee
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_XBEE_EMULATOR_XBEE_EMULATOR_HPP
