// The DDS faults of `pasillo chaos`: the harness moves itself (and so every
// process it starts) into a private network namespace with only a loopback
// interface, then drops packets on that loopback with nftables (dds_loss: 30 %,
// dds_blackout: all), and delays (dds_delay: 80 +- 20 ms) and reorders
// (dds_reorder: 50 ms, 50 % sent at once) them with tc netem when the kernel
// has sch_netem, else with the harness's own userspace delayer: an iptables
// NFQUEUE rule on the loopback's UDP output and a PacketDelayer thread that
// gives each datagram its verdict when it is due (packet_delayer.hpp,
// nfqueue_rule.hpp; the same semantics as netem's). Fast DDS crosses that
// loopback as UDPv4 only (deploy/profiles/loopback.xml: no SHM transport,
// qos.xml: no data sharing), so every DDS message meets the fault. Nothing
// touches a real interface.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_NET_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_NET_HPP

#include <cstdint>
#include <string>

#include "components/cli/chaos/packet_delayer.hpp"

namespace pasillo {
namespace cli {
namespace chaos {

/// What the namespace offers.
struct NetCapabilities {
  bool namespace_ok = false;  ///< the harness runs in its own network namespace
  bool nft = false;           ///< nftables loss rules work there
  bool netem = false;         ///< tc netem works there (first choice for delay and reorder)
  bool nfqueue = false;       ///< the NFQUEUE rule and PacketDelayer work there
  std::string delayer;        ///< what makes dds_delay and dds_reorder ("" : nothing)
  std::string why;            ///< what is missing, one line ("" when everything works)
  bool can_delay() const { return netem || nfqueue; }
};

/// unshare(CLONE_NEWNET) (with a user namespace when not root), loopback up, then probes
/// nft, netem and the NFQUEUE delayer (a datagram to itself). Call before any child
/// exists (the probe's thread has ended when it returns).
NetCapabilities enter_private_network();

/// Applies a DDS fault kind (dds_loss, dds_blackout, dds_delay, dds_reorder) on the
/// namespace's loopback; `seed` draws the delayer's delays; false with *error.
bool start_net_fault(const std::string& kind, uint64_t seed, std::string* error);
/// Removes every rule and qdisc start_net_fault added, and stops the delayer after it
/// released what it held; the delayer's totals (zeros when it was not running).
DelayerStats clear_net_faults();
/// The DelaySpec of dds_delay or dds_reorder (netem's parameters).
DelaySpec delay_spec_of(const std::string& kind);

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_NET_HPP
