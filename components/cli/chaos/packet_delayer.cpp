// PacketDelayer: libnetfilter_queue (metadata only: the verdict needs the id,
// not the payload), an eventfd to wake the thread, ppoll until the next due time.
#include "components/cli/chaos/packet_delayer.hpp"

extern "C" {
#include <libnetfilter_queue/libnetfilter_queue.h>
}
#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <functional>
#include <queue>
#include <random>
#include <vector>

namespace pasillo {
namespace cli {
namespace chaos {

namespace {

using Clock = std::chrono::steady_clock;

struct Held {
  Clock::time_point due;
  uint64_t order;  // ties keep the arrival order
  uint32_t id;
  bool operator>(const Held& o) const { return due != o.due ? due > o.due : order > o.order; }
};

constexpr int kSocketBuffer = 4 << 20;  // [bytes] room for bursts of notifications
constexpr int kMessagesPerWake = 64;    // so that a flood cannot starve the timer

}  // namespace

struct PacketDelayer::Impl {
  nfq_handle* handle = nullptr;
  nfq_q_handle* queue = nullptr;
  int wake_fd = -1;
  std::priority_queue<Held, std::vector<Held>, std::greater<Held>> heap;
  std::mt19937_64 rng;
  double last_draw = 0.0;  // netem's correlated draw
  uint64_t order = 0;
};

PacketDelayer::PacketDelayer(uint16_t queue_num, const DelaySpec& spec, uint64_t seed, size_t cap)
    : queue_num_(queue_num), spec_(spec), seed_(seed), cap_(cap) {}

PacketDelayer::~PacketDelayer() {
  stop();
}

bool PacketDelayer::start(std::string* error) {
  if (impl_) {
    *error = "the packet delayer is already running";
    return false;
  }
  auto impl = std::make_unique<Impl>();
  impl->rng.seed(seed_);
  impl->handle = nfq_open();
  auto fail = [&](const std::string& what) {
    *error = "nfqueue " + std::to_string(queue_num_) + ": " + what + ": " + std::strerror(errno);
    if (impl->queue != nullptr) nfq_destroy_queue(impl->queue);
    if (impl->handle != nullptr) nfq_close(impl->handle);
    if (impl->wake_fd >= 0) ::close(impl->wake_fd);
    return false;
  };
  if (impl->handle == nullptr) return fail("nfq_open");
  // The harness forks and execs its flight's processes: none may keep this socket.
  const int fd = nfq_fd(impl->handle);
  ::fcntl(fd, F_SETFD, ::fcntl(fd, F_GETFD) | FD_CLOEXEC);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  if (nfq_bind_pf(impl->handle, AF_INET) < 0) return fail("nfq_bind_pf");
  impl->queue = nfq_create_queue(
      impl->handle, queue_num_,
      [](nfq_q_handle* qh, nfgenmsg*, nfq_data* nfad, void* data) -> int {
        auto* self = static_cast<PacketDelayer*>(data);
        Impl& in = *self->impl_;
        const nfqnl_msg_packet_hdr* ph = nfq_get_msg_packet_hdr(nfad);
        if (ph == nullptr) return 0;
        const uint32_t id = ntohl(ph->packet_id);
        self->queued_.fetch_add(1, std::memory_order_relaxed);
        const DelaySpec& s = self->spec_;
        if (s.immediate_share > 0.0) {
          // netem's get_crandom(): (1 - rho) * fresh + rho * previous.
          const double fresh = std::uniform_real_distribution<double>(0.0, 1.0)(in.rng);
          const double rho = s.immediate_correlation;
          in.last_draw = (1.0 - rho) * fresh + rho * in.last_draw;
          if (in.last_draw < s.immediate_share) {
            nfq_set_verdict(qh, id, NF_ACCEPT, 0, nullptr);
            self->immediate_.fetch_add(1, std::memory_order_relaxed);
            self->released_.fetch_add(1, std::memory_order_relaxed);
            return 0;
          }
        }
        if (in.heap.size() >= self->cap_) {
          nfq_set_verdict(qh, id, NF_DROP, 0, nullptr);
          self->dropped_.fetch_add(1, std::memory_order_relaxed);
          return 0;
        }
        double delay = s.delay_s;
        if (s.jitter_s > 0.0) {
          delay += std::uniform_real_distribution<double>(-s.jitter_s, s.jitter_s)(in.rng);
        }
        const auto due = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(std::max(0.0, delay)));
        in.heap.push(Held{due, in.order++, id});
        if (in.heap.size() > self->max_held_.load(std::memory_order_relaxed)) {
          self->max_held_.store(in.heap.size(), std::memory_order_relaxed);
        }
        return 0;
      },
      this);
  if (impl->queue == nullptr) return fail("nfq_create_queue");
  if (nfq_set_mode(impl->queue, NFQNL_COPY_META, 0) < 0) return fail("nfq_set_mode");
  // The kernel counts the datagrams awaiting a verdict: its limit stays above ours.
  nfq_set_queue_maxlen(impl->queue, static_cast<uint32_t>(cap_ + 1024));
  nfnl_rcvbufsiz(nfq_nfnlh(impl->handle), kSocketBuffer);
  impl->wake_fd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (impl->wake_fd < 0) return fail("eventfd");
  impl_ = std::move(impl);
  stopping_ = false;
  // The thread takes no signal: SIGINT/SIGTERM stay the harness's main thread's.
  sigset_t all, old;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &old);
  thread_ = std::thread([this] { run(); });
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return true;
}

void PacketDelayer::run() {
  Impl& in = *impl_;
  char buf[8192] __attribute__((aligned));
  const int fd = nfq_fd(in.handle);
  auto release = [&](bool all) {
    const auto now = Clock::now();
    while (!in.heap.empty() && (all || in.heap.top().due <= now)) {
      nfq_set_verdict(in.queue, in.heap.top().id, NF_ACCEPT, 0, nullptr);
      released_.fetch_add(1, std::memory_order_relaxed);
      if (all && in.heap.top().due > now) at_stop_.fetch_add(1, std::memory_order_relaxed);
      in.heap.pop();
    }
  };
  auto receive = [&] {
    for (int i = 0; i < kMessagesPerWake; ++i) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        nfq_handle_packet(in.handle, buf, static_cast<int>(n));
      } else if (n < 0 && errno == ENOBUFS) {
        lost_.fetch_add(1, std::memory_order_relaxed);
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        return;  // EAGAIN: nothing more for now
      }
    }
  };
  for (;;) {
    pollfd fds[2] = {{fd, POLLIN, 0}, {in.wake_fd, POLLIN, 0}};
    timespec wait{};
    timespec* timeout = nullptr;
    if (!in.heap.empty()) {
      const auto left = std::max(Clock::duration::zero(), in.heap.top().due - Clock::now());
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
      wait.tv_sec = static_cast<time_t>(ns / 1000000000);
      wait.tv_nsec = static_cast<long>(ns % 1000000000);
      timeout = &wait;
    }
    (void)::ppoll(fds, 2, timeout, nullptr);
    if ((fds[0].revents & (POLLIN | POLLERR)) != 0) receive();
    release(false);
    if (stopping_.load()) {
      receive();  // what the kernel handed over meanwhile goes too
      release(true);
      return;
    }
  }
}

DelayerStats PacketDelayer::stop() {
  if (impl_) {
    stopping_ = true;
    const uint64_t one = 1;
    (void)!::write(impl_->wake_fd, &one, sizeof one);
    if (thread_.joinable()) thread_.join();
    // Unbinding flushes the kernel's queue (drops whatever is still in it: nothing, unless
    // notifications were lost); the rule's --queue-bypass then accepts everything.
    nfq_destroy_queue(impl_->queue);
    nfq_close(impl_->handle);
    ::close(impl_->wake_fd);
    impl_.reset();
  }
  return stats();
}

DelayerStats PacketDelayer::stats() const {
  DelayerStats s;
  s.queued = queued_.load();
  s.immediate = immediate_.load();
  s.released = released_.load();
  s.released_at_stop = at_stop_.load();
  s.dropped = dropped_.load();
  s.lost_notifications = lost_.load();
  s.max_held = max_held_.load();
  return s;
}

}  // namespace chaos
}  // namespace cli
}  // namespace pasillo
