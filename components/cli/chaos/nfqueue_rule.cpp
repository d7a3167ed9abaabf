// The NFQUEUE rule through the iptables programs (run_command), and its probe:
// one datagram from a socket to itself on 127.0.0.1, seen by a pass-through delayer.
#include "components/cli/chaos/nfqueue_rule.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <vector>

#include "components/cli/chaos/chaos_process.hpp"
#include "components/cli/chaos/packet_delayer.hpp"

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

std::vector<std::string> rule(const std::string& iptables, const char* op, uint16_t queue) {
  // -w: iptables-legacy's lock (/run/xtables.lock) is shared with the host's namespace.
  return {iptables,
          "-w",
          "5",
          op,
          "OUTPUT",
          "-o",
          "lo",
          "-p",
          "udp",
          "-j",
          "NFQUEUE",
          "--queue-num",
          std::to_string(queue),
          "--queue-bypass"};
}

// True when a datagram sent to ourselves on 127.0.0.1 arrives within 1 s.
bool datagram_to_self() {
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (s < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  bool ok = ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
            ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0 &&
            ::sendto(s, "probe", 5, 0, reinterpret_cast<sockaddr*>(&a), sizeof a) == 5;
  pollfd p{s, POLLIN, 0};
  char buf[8];
  ok = ok && ::poll(&p, 1, 1000) == 1 && ::recv(s, buf, sizeof buf, 0) == 5;
  ::close(s);
  return ok;
}

}  // namespace

bool add_nfqueue_rule(const std::string& iptables, uint16_t queue) {
  return run_command(rule(iptables, "-A", queue)) == 0;
}

void remove_nfqueue_rule(const std::string& iptables, uint16_t queue) {
  for (int i = 0; i < 8 && has_nfqueue_rule(iptables, queue); ++i) {
    run_command(rule(iptables, "-D", queue));
  }
}

bool has_nfqueue_rule(const std::string& iptables, uint16_t queue) {
  return run_command(rule(iptables, "-C", queue)) == 0;
}

std::string find_nfqueue_iptables(uint16_t queue, std::string* why) {
  *why = "no iptables program takes an NFQUEUE rule";
  for (const char* iptables : {"iptables", "iptables-legacy"}) {
    PacketDelayer pass(queue, DelaySpec{}, 1);
    std::string e;
    if (!pass.start(&e)) {
      *why = e;
      return "";  // no NFQUEUE in this kernel: no iptables will help
    }
    if (!add_nfqueue_rule(iptables, queue)) continue;
    const bool delivered = datagram_to_self();
    remove_nfqueue_rule(iptables, queue);
    const DelayerStats s = pass.stop();
    if (delivered && s.queued > 0) return iptables;
    *why = std::string(iptables) + "'s NFQUEUE rule did not queue a test datagram";
  }
  return "";
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
