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
  radios_[0] =
      std::make_unique<XbeeRadio>(options_.a, [this](const RfPacket& p) { return transmit(0, p); });
  radios_[1] =
      std::make_unique<XbeeRadio>(options_.b, [this](const RfPacket& p) { return transmit(1, p); });
}

bool XbeeEmulator::open(std::string* error) {
  if (!ptys_[0].open(options_.baud, options_.a_link, error)) return false;
  if (!ptys_[1].open(options_.baud, options_.b_link, error)) {
    ptys_[0].close();
    return false;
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
  XbeeRadio& other = *radios_[1 - from];
  const bool broadcast = packet.destination64 == core::link::kBroadcast64;
  const bool addressed = broadcast || packet.destination64 == other.config().address64;
  const bool lost =
      options_.loss > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < options_.loss;
  uint8_t status = kDeliverySuccess;
  if (!addressed) {
    ++air_.unheard;
    status = broadcast ? kDeliverySuccess : kDeliveryNotFound;
  } else if (lost) {
    ++air_.lost;
    status = broadcast ? kDeliverySuccess : kDeliveryNetworkAck;
  } else if (other.on_air(packet)) {
    ++air_.delivered;
  } else {
    ++air_.unheard;  // PAN or channel differ: no ACK
    status = broadcast ? kDeliverySuccess : kDeliveryNetworkAck;
  }
  if (options_.verbose) {
    std::fprintf(stderr, "pasillo-xbee-emulator: rf %c->%016llX bytes=%zu status=0x%02X\n",
                 from == 0 ? 'A' : 'B', static_cast<unsigned long long>(packet.destination64),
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
    for (int i = 0; i < 2; ++i) radios_[i]->take_host_output(&out_[i]);
    for (int i = 0; i < 2; ++i) {
      if (!flush(i, &error)) {
        std::fprintf(stderr, "pasillo-xbee-emulator: error: %s\n", error.c_str());
        return 1;
      }
    }
    pollfd fds[3];
    fds[0] = pollfd{stop_fd, POLLIN, 0};
    for (int i = 0; i < 2; ++i) {
      short events = POLLIN;
      if (!out_[i].empty()) events = static_cast<short>(events | POLLOUT);
      fds[i + 1] = pollfd{ptys_[i].master_fd(), events, 0};
    }
    const int r = ::poll(fds, 3, 50);
    if (r < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "pasillo-xbee-emulator: error: poll failed: %s\n", std::strerror(errno));
      return 1;
    }
    if ((fds[0].revents & (POLLIN | POLLHUP)) != 0) return 0;
    const uint32_t now = now_ms();
    for (int i = 0; i < 2; ++i) {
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
  for (int i = 0; i < 2; ++i) {
    const RadioStats& r = radios_[i]->stats();
    char line[320];
    std::snprintf(line, sizeof(line),
                  "%s=%c frames_good=%u frames_bad=%u unsupported=%u malformed=%u tx=%u "
                  "delivered=%u failed=%u rx=%u at=%u overflowed=%u",
                  i == 0 ? "radio" : " radio", i == 0 ? 'A' : 'B', r.frames_good, r.frames_bad,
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
