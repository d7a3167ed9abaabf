// The DDS faults of `pasillo chaos`: the harness moves itself (and so every
// process it starts) into a private network namespace with only a loopback
// interface, then drops packets on that loopback with nftables (dds_loss: 30 %,
// dds_blackout: all) and, when the kernel has sch_netem, delays (dds_delay) and
// reorders (dds_reorder) them with tc netem. Nothing touches a real interface.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_NET_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_NET_HPP

#include <string>

namespace pasillo {
namespace cli {
namespace chaos {

/// What the namespace offers.
struct NetCapabilities {
  bool namespace_ok = false;  ///< the harness runs in its own network namespace
  bool nft = false;           ///< nftables loss rules work there
  bool netem = false;         ///< tc netem works there
  std::string why;            ///< what is missing, one line ("" when everything works)
};

/// unshare(CLONE_NEWNET) (with a user namespace when not root), loopback up, then probes
/// nft and netem. Call before any thread or child exists.
NetCapabilities enter_private_network();

/// Applies a DDS fault kind (dds_loss, dds_blackout, dds_delay, dds_reorder) on the
/// namespace's loopback; false with *error.
bool start_net_fault(const std::string& kind, std::string* error);
/// Removes every rule and qdisc start_net_fault added.
void clear_net_faults();

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_CHAOS_NET_HPP
