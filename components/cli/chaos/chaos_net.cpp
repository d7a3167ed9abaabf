// Network namespace, loopback up (SIOCSIFFLAGS), nft, tc and iptables through their
// programs, and the NFQUEUE delayer of the fault in progress (one at a time).
#include "components/cli/chaos/chaos_net.hpp"

#include <fcntl.h>
#include <net/if.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>

#include "components/cli/chaos/chaos_process.hpp"
#include "components/cli/chaos/nfqueue_rule.hpp"

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

constexpr uint16_t kQueue = 13;  // the namespace is ours: any queue number is free

// This process's namespace (one per process): what it offers, the fault's delayer.
struct NetState {
  bool netem = false;
  std::string iptables;  // whose NFQUEUE rule works ("" : none)
  std::unique_ptr<PacketDelayer> delayer;
};
NetState& state() {
  static NetState s;
  return s;
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f.flush());
}

bool loopback_up() {
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (s < 0) return false;
  ifreq req;
  std::memset(&req, 0, sizeof req);
  std::strncpy(req.ifr_name, "lo", IFNAMSIZ - 1);
  bool ok = ::ioctl(s, SIOCGIFFLAGS, &req) == 0;
  req.ifr_flags = static_cast<short>(req.ifr_flags | IFF_UP | IFF_RUNNING);
  ok = ok && ::ioctl(s, SIOCSIFFLAGS, &req) == 0;
  ::close(s);
  return ok;
}

std::string loss_rules(int percent) {
  // Output hook of the namespace: every datagram a process sends on the loopback.
  return "table inet pasillo_chaos {\n"
         "  chain out {\n"
         "    type filter hook output priority 0; policy accept;\n"
         "    meta l4proto udp " +
         (percent >= 100 ? std::string() : "numgen random mod 100 < " + std::to_string(percent)) +
         " counter drop\n"
         "  }\n"
         "}\n";
}

}  // namespace

NetCapabilities enter_private_network() {
  NetCapabilities caps;
  const uid_t uid = ::getuid();
  const gid_t gid = ::getgid();
  if (::unshare(CLONE_NEWNET) != 0) {
    if (::unshare(CLONE_NEWUSER | CLONE_NEWNET) != 0) {
      caps.why = std::string("no network namespace (unshare: ") + std::strerror(errno) + ")";
      return caps;
    }
    write_file("/proc/self/setgroups", "deny");
    write_file("/proc/self/uid_map", "0 " + std::to_string(uid) + " 1");
    write_file("/proc/self/gid_map", "0 " + std::to_string(gid) + " 1");
  }
  if (!loopback_up()) {
    caps.why = "the namespace's loopback cannot be brought up";
    return caps;
  }
  caps.namespace_ok = true;
  caps.nft = run_command({"nft", "-f", "-"}, loss_rules(0)) == 0;
  if (caps.nft) run_command({"nft", "delete", "table", "inet", "pasillo_chaos"});
  caps.netem =
      run_command({"tc", "qdisc", "add", "dev", "lo", "root", "netem", "delay", "1ms"}) == 0;
  if (caps.netem) run_command({"tc", "qdisc", "del", "dev", "lo", "root"});
  std::string no_nfqueue;
  state().iptables = find_nfqueue_iptables(kQueue, &no_nfqueue);
  state().netem = caps.netem;
  caps.nfqueue = !state().iptables.empty();
  if (caps.netem) {
    caps.delayer = "tc netem";
  } else if (caps.nfqueue) {
    caps.delayer = "the NFQUEUE delayer (" + state().iptables + ", no sch_netem in this kernel)";
  }
  if (!caps.nft) caps.why = "nft does not work in the namespace: dds_loss and dds_blackout skipped";
  if (!caps.can_delay()) {
    caps.why += std::string(caps.why.empty() ? "" : "; ") +
                "no sch_netem in this kernel and no NFQUEUE delayer (" + no_nfqueue +
                "): dds_delay and dds_reorder skipped";
  }
  return caps;
}

DelaySpec delay_spec_of(const std::string& kind) {
  DelaySpec d;
  if (kind == "dds_delay") {  // netem delay 80ms 20ms
    d.delay_s = 0.080;
    d.jitter_s = 0.020;
  } else if (kind == "dds_reorder") {  // netem delay 50ms reorder 50% 50%
    d.delay_s = 0.050;
    d.immediate_share = 0.5;
    d.immediate_correlation = 0.5;
  }
  return d;
}

namespace {

bool start_delayer(const std::string& kind, uint64_t seed, std::string* error) {
  NetState& s = state();
  s.delayer = std::make_unique<PacketDelayer>(kQueue, delay_spec_of(kind), seed);
  if (!s.delayer->start(error)) {
    s.delayer.reset();
    return false;
  }
  if (!add_nfqueue_rule(s.iptables, kQueue)) {
    s.delayer.reset();
    *error = kind + ": the NFQUEUE rule could not be installed";
    return false;
  }
  return true;
}

}  // namespace

bool start_net_fault(const std::string& kind, uint64_t seed, std::string* error) {
  const bool delay_kind = kind == "dds_delay" || kind == "dds_reorder";
  if (delay_kind && !state().netem) {
    if (state().iptables.empty()) {
      *error = kind + ": neither netem nor the NFQUEUE delayer works here";
      return false;
    }
    clear_net_faults();  // one fault at a time
    return start_delayer(kind, seed, error);
  }
  int rc = -1;
  if (kind == "dds_loss") rc = run_command({"nft", "-f", "-"}, loss_rules(30));
  if (kind == "dds_blackout") rc = run_command({"nft", "-f", "-"}, loss_rules(100));
  if (kind == "dds_delay") {
    rc = run_command({"tc", "qdisc", "add", "dev", "lo", "root", "netem", "delay", "80ms", "20ms"});
  }
  if (kind == "dds_reorder") {
    rc = run_command({"tc", "qdisc", "add", "dev", "lo", "root", "netem", "delay", "50ms",
                      "reorder", "50%", "50%"});
  }
  if (rc != 0) *error = kind + ": the rule could not be installed";
  return rc == 0;
}

DelayerStats clear_net_faults() {
  NetState& s = state();
  DelayerStats totals;
  if (s.delayer) {
    // The held datagrams go now; until the rule is gone, --queue-bypass lets the new ones
    // pass the unbound queue.
    totals = s.delayer->stop();
    s.delayer.reset();
    remove_nfqueue_rule(s.iptables, kQueue);
  }
  run_command({"nft", "delete", "table", "inet", "pasillo_chaos"});
  run_command({"tc", "qdisc", "del", "dev", "lo", "root"});
  return totals;
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
