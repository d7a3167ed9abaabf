// The iptables rule that hands the namespace's loopback UDP datagrams to an
// NFQUEUE queue (for PacketDelayer), and the probe that finds an iptables
// whose NFQUEUE target really delivers there. The kernel needs
// NETFILTER_NETLINK_QUEUE and XT_TARGET_NFQUEUE (iptables-nft reaches the
// xt target through NFT_COMPAT; nft's own `queue` statement needs NFT_QUEUE,
// which is why this goes through iptables). --queue-bypass: while no program
// listens on the queue, the datagrams pass untouched.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_NFQUEUE_RULE_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_NFQUEUE_RULE_HPP

#include <cstdint>
#include <string>

namespace pasillo {
namespace cli {
namespace chaos {

/// `iptables -A OUTPUT -o lo -p udp -j NFQUEUE --queue-num queue --queue-bypass` with the
/// program `iptables` (iptables, iptables-legacy); true when it took the rule.
bool add_nfqueue_rule(const std::string& iptables, uint16_t queue);
/// Removes that rule (every copy of it).
void remove_nfqueue_rule(const std::string& iptables, uint16_t queue);
/// True while that rule is in the OUTPUT chain (iptables -C).
bool has_nfqueue_rule(const std::string& iptables, uint16_t queue);

/// The first of iptables, iptables-legacy whose rule sends a test datagram on 127.0.0.1
/// through a PacketDelayer on `queue`; "" (with *why) when none does. Leaves no rule.
std::string find_nfqueue_iptables(uint16_t queue, std::string* why);

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_NFQUEUE_RULE_HPP
