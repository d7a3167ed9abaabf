// A userspace stand-in for tc netem's delay and reorder, for kernels without
// sch_netem: the datagrams an iptables NFQUEUE rule queues (nfqueue_rule.hpp)
// are held and given their verdict (NF_ACCEPT, by packet id) when they are due.
// One thread waits on the queue's netlink socket and on a min-heap of due
// times; held datagrams beyond a cap are dropped and counted; stop() releases
// everything still held. Same semantics as netem: `delay D J` gives each
// datagram its own uniform delay in [D - J, D + J] (so, like netem, it
// reorders as a side effect); `reorder P C` sends a share P of the datagrams
// (netem's correlated draw, correlation C) at once, so that they overtake.
#ifndef PASILLO_COMPONENTS_CLI_CHAOS_PACKET_DELAYER_HPP
#define PASILLO_COMPONENTS_CLI_CHAOS_PACKET_DELAYER_HPP

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace pasillo {
namespace cli {
namespace chaos {

/// What the delayer does to each datagram.
struct DelaySpec {
  double delay_s = 0.0;              ///< [s] base delay (netem's `delay D`)
  double jitter_s = 0.0;             ///< [s] uniform +- around it (netem's `delay D J`)
  double immediate_share = 0.0;      ///< 0..1 sent at once (netem's `reorder P`)
  double immediate_correlation = 0;  ///< 0..1 of the previous draw (netem's `reorder P C`)
};

/// What the delayer did since start().
struct DelayerStats {
  uint64_t queued = 0;              ///< datagrams the kernel handed over
  uint64_t immediate = 0;           ///< of them, released at once
  uint64_t released = 0;            ///< NF_ACCEPT given (at once, when due or at stop)
  uint64_t released_at_stop = 0;    ///< of them, still held when stop() came
  uint64_t dropped = 0;             ///< NF_DROP: more than `cap` held
  uint64_t lost_notifications = 0;  ///< ENOBUFS on the netlink socket (kernel drops those)
  size_t max_held = 0;              ///< most datagrams held at once
};

/// Holds the datagrams of one NFQUEUE queue number and releases them when due.
class PacketDelayer {
 public:
  static constexpr size_t kDefaultCap = 4096;

  PacketDelayer(uint16_t queue_num, const DelaySpec& spec, uint64_t seed, size_t cap = kDefaultCap);
  ~PacketDelayer();
  PacketDelayer(const PacketDelayer&) = delete;
  PacketDelayer& operator=(const PacketDelayer&) = delete;

  /// Binds the queue (the netlink socket is close-on-exec) and starts the thread; false
  /// with *error. Install the NFQUEUE rule after this, remove it before stop().
  bool start(std::string* error);
  /// Releases every held datagram (NF_ACCEPT), unbinds the queue, joins the thread; the
  /// totals. Idempotent.
  DelayerStats stop();
  /// The totals so far (from any thread).
  DelayerStats stats() const;

 private:
  struct Impl;
  void run();

  const uint16_t queue_num_;
  const DelaySpec spec_;
  const uint64_t seed_;
  const size_t cap_;
  std::unique_ptr<Impl> impl_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::atomic<uint64_t> queued_{0}, immediate_{0}, released_{0}, at_stop_{0}, dropped_{0}, lost_{0};
  std::atomic<size_t> max_held_{0};
};

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_CHAOS_PACKET_DELAYER_HPP
