// XbeeEmulator: two radios, the lossy RF channel and the pty poll loop.
#include "components/xbee_emulator/xbee_emulator.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "core/link/xbee_api.hpp"

namespace pasillo {
namespace xbee {
namespace {
constexpr size_t kMaxQueued = 64u * 1024u;  // bytes kept for a host that does not read
}  // namespace

XbeeEmulator::XbeeEmulator(XbeeEmulatorOptions options)
    : options_(std::move(options)), rng_(options_.seed), start_(std::chrono::steady_clock::now()) {
  options_.r.promiscuous = true;
  count_ = options_.rogue ? 3 : 2;
  const RadioConfig* configs[kMaxRadios] = {&options_.a, &options_.b, &options_.r};
  for (int i = 0; i < count_; ++i) {
    radios_[i] = std::make_unique<XbeeRadio>(
        *configs[i], [this, i](const RfPacket& p) { return transmit(i, p); });
  }
}

bool XbeeEmulator::open(std::string* error) {
  const std::string* links[kMaxRadios] = {&options_.a_link, &options_.b_link, &options_.rogue_link};
  for (int i = 0; i < count_; ++i) {
    if (!ptys_[i].open(options_.baud, *links[i], error)) {
      for (int k = 0; k < i; ++k) ptys_[k].close();
      return false;
    }
  }
  start_ = std::chrono::steady_clock::now();
  return true;
}

uint32_t XbeeEmulator::now_ms() const {
  return static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                   std::chrono::steady_clock::now() - start_)
                                   .count());
}

uint8_t XbeeEmulator::transmit(int from, const RfPacket& packet) {
  ++air_.packets;
  const bool broadcast = packet.destination64 == core::link::kBroadcast64;
  // The addressee: the other radio with that address (a sniffer never acknowledges).
  bool addressed = broadcast;
  for (int i = 0; i < count_; ++i) {
    if (i != from && !radios_[i]->config().promiscuous &&
        packet.destination64 == radios_[i]->config().address64) {
      addressed = true;
    }
  }
  const bool lost =
      options_.loss > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < options_.loss;
  bool heard = false;  // by a radio that is not a sniffer
  if (!lost) {
    for (int i = 0; i < count_; ++i) {
      if (i != from && radios_[i]->on_air(packet) && !radios_[i]->config().promiscuous) {
        heard = true;
      }
    }
  }
  uint8_t status = kDeliverySuccess;
  if (!addressed) {
    ++air_.unheard;
    status = broadcast ? kDeliverySuccess : kDeliveryNotFound;
  } else if (lost) {
    ++air_.lost;
    status = broadcast ? kDeliverySuccess : kDeliveryNetworkAck;
  } else if (heard) {
    ++air_.delivered;
  } else {
    ++air_.unheard;  // PAN or channel differ: no ACK
    status = broadcast ? kDeliverySuccess : kDeliveryNetworkAck;
  }
  if (options_.verbose) {
    std::fprintf(stderr, "pasillo-xbee-emulator: rf %c->%016llX bytes=%zu status=0x%02X\n",
                 "ABR"[from], static_cast<unsigned long long>(packet.destination64),
                 packet.data.size(), status);
  }
  return status;
}

bool XbeeEmulator::flush(int index, std::string* error) {
  std::vector<uint8_t>& q = out_[index];
  if (q.empty()) return true;
  const ssize_t w = ::write(ptys_[index].master_fd(), q.data(), q.size());
  if (w > 0) {
    q.erase(q.begin(), q.begin() + w);
  } else if (w < 0 && errno != EAGAIN && errno != EINTR && errno != EIO) {
    *error = ptys_[index].client_path() + ": write failed: " + std::strerror(errno);
    return false;
  }
  if (q.size() > kMaxQueued) {
    ++overflowed_[index];
    q.clear();  // nobody reads this side: drop what waits, as a radio's buffer would
  }
  return true;
}

int XbeeEmulator::run(int stop_fd) {
  uint8_t buf[512];
  std::string error;
  for (;;) {
    for (int i = 0; i < count_; ++i) radios_[i]->take_host_output(&out_[i]);
    for (int i = 0; i < count_; ++i) {
      if (!flush(i, &error)) {
        std::fprintf(stderr, "pasillo-xbee-emulator: error: %s\n", error.c_str());
        return 1;
      }
    }
    pollfd fds[kMaxRadios + 1];
    fds[0] = pollfd{stop_fd, POLLIN, 0};
    for (int i = 0; i < count_; ++i) {
      short events = POLLIN;
      if (!out_[i].empty()) events = static_cast<short>(events | POLLOUT);
      fds[i + 1] = pollfd{ptys_[i].master_fd(), events, 0};
    }
    const int r = ::poll(fds, static_cast<nfds_t>(count_ + 1), 50);
    if (r < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "pasillo-xbee-emulator: error: poll failed: %s\n", std::strerror(errno));
      return 1;
    }
    if ((fds[0].revents & (POLLIN | POLLHUP)) != 0) return 0;
    const uint32_t now = now_ms();
    for (int i = 0; i < count_; ++i) {
      if ((fds[i + 1].revents & POLLIN) == 0) {
        radios_[i]->on_host_bytes(nullptr, 0, now);  // partial-frame timeout
        continue;
      }
      const ssize_t got = ::read(ptys_[i].master_fd(), buf, sizeof(buf));
      if (got > 0) radios_[i]->on_host_bytes(buf, static_cast<size_t>(got), now);
    }
  }
}

std::string XbeeEmulator::stats_line() const {
  std::string s;
  for (int i = 0; i < count_; ++i) {
    const RadioStats& r = radios_[i]->stats();
    char line[320];
    std::snprintf(line, sizeof(line),
                  "%s=%c frames_good=%u frames_bad=%u unsupported=%u malformed=%u tx=%u "
                  "delivered=%u failed=%u rx=%u at=%u overflowed=%u",
                  i == 0 ? "radio" : " radio", "ABR"[i], r.frames_good, r.frames_bad,
                  r.frames_unsupported, r.frames_malformed, r.tx_requests, r.tx_delivered,
                  r.tx_failed, r.rx_delivered, r.at_commands, overflowed_[i]);
    s += line;
  }
  char air[160];
  std::snprintf(air, sizeof(air), " air packets=%u lost=%u delivered=%u unheard=%u", air_.packets,
                air_.lost, air_.delivered, air_.unheard);
  return s + air;
}

}  // namespace xbee
}  // namespace pasillo
