// The chaos harness's dds_delay and dds_reorder on the loopback of a private
// network namespace (a forked child enters one, like `pasillo chaos`): UDP
// datagrams over 127.0.0.1 through start_net_fault (netem where the kernel has
// it, else the NFQUEUE PacketDelayer), their delays measured; clear_net_faults
// releases everything and leaves no rule; the delayer's cap drops and counts.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "components/cli/chaos/chaos_net.hpp"
#include "components/cli/chaos/nfqueue_rule.hpp"
#include "components/cli/chaos/packet_delayer.hpp"

namespace pasillo {
namespace cli {
namespace chaos {
namespace {

using Clock = std::chrono::steady_clock;

// What one child measured, back through a pipe (trivially copyable).
struct Measured {
  char skip[256] = {};  // not empty: why the test cannot run here
  bool by_nfqueue = false;
  int sent = 0;
  int delivered = 0;
  double mean_ms = 0, min_ms = 0, p10_ms = 0, p50_ms = 0, p90_ms = 0, max_ms = 0;
  int under_20ms = 0;             // sent at once (dds_reorder's overtakers)
  int over_45ms = 0;              // held for the delay
  int inversions = 0;             // arrivals with a lower sequence number than one before them
  double after_clear_max_ms = 0;  // datagrams sent after clear_net_faults
  int after_clear_delivered = 0;
  bool rule_left = false;  // an NFQUEUE rule or a netem qdisc after clear_net_faults
  DelayerStats stats;
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

// A UDP socket on 127.0.0.1 (port chosen by the kernel).
int loopback_socket(sockaddr_in* addr) {
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  *addr = a;
  return s;
}

struct Datagram {
  uint32_t seq;
  int64_t sent_ns;
};

// Sends `count` datagrams `spacing_ms` apart and collects them until `linger_ms` after
// the last one; latencies [ms] in arrival order (seq, latency). `between` runs right
// after the last send.
std::vector<std::pair<uint32_t, double>> exchange(int count, double spacing_ms, double linger_ms,
                                                  const std::function<void()>& between = {}) {
  sockaddr_in to{}, from{};
  const int rx = loopback_socket(&to);
  const int tx = loopback_socket(&from);
  std::vector<std::pair<uint32_t, double>> got;
  std::atomic<bool> sending{true};
  std::atomic<int64_t> last_sent_ns{0};
  std::thread receiver([&] {
    for (;;) {
      pollfd p{rx, POLLIN, 0};
      if (::poll(&p, 1, 5) == 1) {
        Datagram d{};
        if (::recv(rx, &d, sizeof d, 0) == sizeof d) {
          got.emplace_back(d.seq, static_cast<double>(now_ns() - d.sent_ns) / 1e6);
        }
      } else if (!sending && static_cast<double>(now_ns() - last_sent_ns) / 1e6 > linger_ms) {
        return;
      }
    }
  });
  const auto t0 = Clock::now();
  for (int i = 0; i < count; ++i) {
    std::this_thread::sleep_until(
        t0 + std::chrono::microseconds(static_cast<int>(i * spacing_ms * 1000)));
    const Datagram d{static_cast<uint32_t>(i), now_ns()};
    ::sendto(tx, &d, sizeof d, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
  if (between) between();
  last_sent_ns = now_ns();
  sending = false;
  receiver.join();
  ::close(rx);
  ::close(tx);
  return got;
}

void summarize(const std::vector<std::pair<uint32_t, double>>& got, Measured* m) {
  m->delivered = static_cast<int>(got.size());
  std::vector<double> lat;
  uint32_t highest = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    lat.push_back(got[i].second);
    if (i > 0 && got[i].first < highest) ++m->inversions;
    highest = std::max(highest, got[i].first);
    if (got[i].second < 20.0) ++m->under_20ms;
    if (got[i].second > 45.0) ++m->over_45ms;
  }
  if (lat.empty()) return;
  std::sort(lat.begin(), lat.end());
  double sum = 0;
  for (double v : lat) sum += v;
  m->mean_ms = sum / static_cast<double>(lat.size());
  m->min_ms = lat.front();
  m->max_ms = lat.back();
  m->p10_ms = lat[lat.size() / 10];
  m->p50_ms = lat[lat.size() / 2];
  m->p90_ms = lat[lat.size() * 9 / 10];
}

// Any NFQUEUE rule (iptables-nft or legacy) or netem qdisc left in this namespace.
bool fault_left() {
  FILE* p = ::popen(
      "(iptables-save; iptables-legacy-save; tc qdisc show dev lo) 2>/dev/null | "
      "grep -c -E 'NFQUEUE|netem'",
      "r");
  if (p == nullptr) return true;
  int n = 0;
  if (std::fscanf(p, "%d", &n) != 1) n = 0;
  ::pclose(p);
  return n > 0;
}

// Runs `body` in a forked child that entered its own network namespace as the harness
// does; what it measured, or a skip reason.
Measured in_private_network(const std::function<void(const NetCapabilities&, Measured*)>& body) {
  int fds[2];
  Measured m;
  if (::pipe(fds) != 0) {
    std::snprintf(m.skip, sizeof m.skip, "pipe: %s", std::strerror(errno));
    return m;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    Measured r;
    const NetCapabilities caps = enter_private_network();
    if (!caps.namespace_ok) {
      std::snprintf(r.skip, sizeof r.skip, "no private network namespace here: %s",
                    caps.why.c_str());
    } else {
      r.by_nfqueue = caps.nfqueue && !caps.netem;
      body(caps, &r);
    }
    (void)!::write(fds[1], &r, sizeof r);
    ::_exit(0);
  }
  ::close(fds[1]);
  size_t got = 0;
  auto* bytes = reinterpret_cast<char*>(&m);
  for (;;) {
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, 60000) != 1) break;
    const ssize_t n = ::read(fds[0], bytes + got, sizeof m - got);
    if (n <= 0) break;
    got += static_cast<size_t>(n);
    if (got == sizeof m) break;
  }
  ::close(fds[0]);
  if (got != sizeof m) {
    ::kill(pid, SIGKILL);
    m = Measured{};
    ADD_FAILURE() << "the namespace child sent no result";
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return m;
}

// dds_delay or dds_reorder on 300 datagrams 3 ms apart, then cleared.
Measured measure_fault(const std::string& kind, uint64_t seed) {
  return in_private_network([&](const NetCapabilities& caps, Measured* m) {
    if (!caps.can_delay()) {
      std::snprintf(m->skip, sizeof m->skip, "%s", caps.why.c_str());
      return;
    }
    std::string e;
    if (!start_net_fault(kind, seed, &e)) {
      std::snprintf(m->skip, sizeof m->skip, "start_net_fault: %s", e.c_str());
      return;
    }
    m->sent = 300;
    summarize(exchange(m->sent, 3.0, 300.0), m);
    m->stats = clear_net_faults();
    m->rule_left = fault_left();
    Measured after;
    summarize(exchange(20, 1.0, 100.0), &after);
    m->after_clear_delivered = after.delivered;
    m->after_clear_max_ms = after.max_ms;
  });
}

void print(const std::string& what, const Measured& m) {
  std::printf(
      "%s (%s): %d/%d delivered, latency [ms] min %.1f p10 %.1f p50 %.1f mean %.1f p90 %.1f "
      "max %.1f; < 20 ms %d, > 45 ms %d, out of order %d; delayer: queued %llu at once %llu "
      "dropped %llu max held %zu released at stop %llu lost notifications %llu\n",
      what.c_str(), m.by_nfqueue ? "NFQUEUE delayer" : "netem", m.delivered, m.sent, m.min_ms,
      m.p10_ms, m.p50_ms, m.mean_ms, m.p90_ms, m.max_ms, m.under_20ms, m.over_45ms, m.inversions,
      static_cast<unsigned long long>(m.stats.queued),
      static_cast<unsigned long long>(m.stats.immediate),
      static_cast<unsigned long long>(m.stats.dropped), m.stats.max_held,
      static_cast<unsigned long long>(m.stats.released_at_stop),
      static_cast<unsigned long long>(m.stats.lost_notifications));
}

void expect_clean_after(const Measured& m) {
  EXPECT_FALSE(m.rule_left) << "an NFQUEUE rule or a netem qdisc is left after clear_net_faults";
  EXPECT_EQ(m.after_clear_delivered, 20);
  // No datagram reaches the delayer after the clear (stats.queued == sent below); the
  // latency bound only has to tell "not held for 50-100 ms" on a busy machine.
  EXPECT_LT(m.after_clear_max_ms, 45.0) << "datagrams are still delayed after clear_net_faults";
  if (m.by_nfqueue) {
    EXPECT_EQ(m.stats.queued, static_cast<uint64_t>(m.sent));
    EXPECT_EQ(m.stats.released, m.stats.queued);
    EXPECT_EQ(m.stats.dropped, 0u);
    EXPECT_EQ(m.stats.lost_notifications, 0u);
    EXPECT_LT(m.stats.max_held, PacketDelayer::kDefaultCap);
  }
}

TEST(PacketDelayer, DdsDelayHoldsEveryDatagram80PlusMinus20Ms) {
  const Measured m = measure_fault("dds_delay", 5);
  if (m.skip[0] != '\0') GTEST_SKIP() << m.skip;
  print("dds_delay", m);
  EXPECT_EQ(m.delivered, m.sent) << "datagrams lost";
  // Lateness on a busy machine only adds (it cannot make a datagram early): a hard lower
  // bound, the median (robust to a stalled wake-up) near 80 ms, loose upper tails.
  EXPECT_GE(m.min_ms, 55.0);
  EXPECT_GE(m.p50_ms, 70.0);
  EXPECT_LE(m.p50_ms, 100.0);
  EXPECT_LE(m.p90_ms, 200.0);
  expect_clean_after(m);
}

TEST(PacketDelayer, DdsReorderSendsHalfAtOnceSoTheyOvertake) {
  const Measured m = measure_fault("dds_reorder", 7);
  if (m.skip[0] != '\0') GTEST_SKIP() << m.skip;
  print("dds_reorder", m);
  EXPECT_EQ(m.delivered, m.sent) << "datagrams lost";
  // The delayer's own decisions (free of the machine's timing): about half at once.
  if (m.by_nfqueue) {
    EXPECT_GE(m.stats.immediate, m.stats.queued * 35 / 100);
    EXPECT_LE(m.stats.immediate, m.stats.queued * 65 / 100);
  }
  // Measured: the held half cannot arrive early; a busy machine may stall some of the
  // immediate ones past 20 ms, never most of them.
  EXPECT_GE(m.over_45ms, m.sent * 35 / 100);
  EXPECT_GE(m.under_20ms, m.sent * 25 / 100);
  EXPECT_GT(m.inversions, m.sent / 10) << "too few datagrams overtook";
  expect_clean_after(m);
}

TEST(PacketDelayer, ClearReleasesWhatIsHeldAtOnce) {
  const Measured m = in_private_network([](const NetCapabilities& caps, Measured* r) {
    if (!caps.can_delay()) {
      std::snprintf(r->skip, sizeof r->skip, "%s", caps.why.c_str());
      return;
    }
    std::string e;
    if (!start_net_fault("dds_delay", 9, &e)) {
      std::snprintf(r->skip, sizeof r->skip, "start_net_fault: %s", e.c_str());
      return;
    }
    // 100 datagrams in 10 ms, cleared right after: most are still held then.
    r->sent = 100;
    double clear_took_ms = 0.0;
    summarize(exchange(r->sent, 0.1, 200.0,
                       [&] {
                         const auto t = Clock::now();
                         r->stats = clear_net_faults();
                         clear_took_ms = ms_since(t);
                       }),
              r);
    r->rule_left = fault_left();
    r->after_clear_max_ms = clear_took_ms;  // reused: how long clear_net_faults took
    r->after_clear_delivered = 20;
  });
  if (m.skip[0] != '\0') GTEST_SKIP() << m.skip;
  print("dds_delay cleared after 10 ms", m);
  EXPECT_EQ(m.delivered, m.sent) << "clear_net_faults lost held datagrams";
  EXPECT_FALSE(m.rule_left);
  if (m.by_nfqueue) {
    EXPECT_EQ(m.stats.released, m.stats.queued);
    EXPECT_EQ(m.stats.dropped, 0u);
    // Released at the stop, not when due: the clear comes right after the 10 ms of sends,
    // long before the first one is due (60 ms), unless the machine stalled it.
    EXPECT_GE(m.stats.released_at_stop, static_cast<uint64_t>(m.sent) / 2);
    EXPECT_LT(m.max_ms, 10.0 + m.after_clear_max_ms + 40.0);
  }
}

TEST(PacketDelayer, DropsAndCountsBeyondItsCap) {
  const Measured m = in_private_network([](const NetCapabilities& caps, Measured* r) {
    if (!caps.nfqueue) {
      std::snprintf(r->skip, sizeof r->skip, "the NFQUEUE delayer does not work here: %s",
                    caps.why.c_str());
      return;
    }
    std::string why;
    const std::string iptables = find_nfqueue_iptables(21, &why);
    PacketDelayer delayer(21, DelaySpec{0.2, 0.0, 0.0, 0.0}, 1, 20);
    std::string e;
    if (!delayer.start(&e) || !add_nfqueue_rule(iptables, 21)) {
      std::snprintf(r->skip, sizeof r->skip, "delayer or rule: %s %s", e.c_str(), why.c_str());
      return;
    }
    r->by_nfqueue = true;
    r->sent = 50;
    summarize(exchange(r->sent, 0.2, 400.0), r);
    remove_nfqueue_rule(iptables, 21);
    r->rule_left = has_nfqueue_rule(iptables, 21);
    r->stats = delayer.stop();
  });
  if (m.skip[0] != '\0') GTEST_SKIP() << m.skip;
  print("cap 20, 200 ms", m);
  EXPECT_EQ(m.stats.queued, 50u);
  EXPECT_EQ(m.stats.dropped, 30u);
  EXPECT_EQ(m.stats.max_held, 20u);
  EXPECT_EQ(m.delivered, 20);
  EXPECT_GE(m.min_ms, 190.0);
  EXPECT_FALSE(m.rule_left);
}

}  // namespace
}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
