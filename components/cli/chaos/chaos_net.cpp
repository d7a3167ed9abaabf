// Network namespace, loopback up (SIOCSIFFLAGS), nft and tc through their programs.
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

#include "components/cli/chaos/chaos_process.hpp"

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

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
  if (!caps.nft) caps.why = "nft does not work in the namespace: dds_loss and dds_blackout skipped";
  if (!caps.netem) {
    caps.why += std::string(caps.why.empty() ? "" : "; ") +
                "no sch_netem in this kernel: dds_delay and dds_reorder skipped";
  }
  return caps;
}

bool start_net_fault(const std::string& kind, std::string* error) {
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

void clear_net_faults() {
  run_command({"nft", "delete", "table", "inet", "pasillo_chaos"});
  run_command({"tc", "qdisc", "del", "dev", "lo", "root"});
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
