// FaultyLinkPort: the injection on reads (gateway -> firmware) and writes
// (firmware -> gateway); the tap parses the delivered bytes as the firmware does.
#include "components/sim/link_faults.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "core/link/xbee_api.hpp"

namespace pasillo {
namespace simproc {

FaultyLinkPort::FaultyLinkPort(firmware::hal::SciPort& inner, uint64_t seed, SetpointTap tap)
    : inner_(inner), rng_(seed), tap_(std::move(tap)) {}

size_t FaultyLinkPort::spoil(uint8_t* bytes, size_t n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i) {
    uint8_t b = bytes[i];
    if (fault_ == LinkFault::kCorrupt && u(rng_) < 0.02) {
      b = static_cast<uint8_t>(b ^ (1u << (rng_() % 8u)));
      ++stats_.corrupted;
    } else if (fault_ == LinkFault::kDrop && u(rng_) < 0.05) {
      ++stats_.dropped;
      continue;
    }
    bytes[kept++] = b;
  }
  return kept;
}

void FaultyLinkPort::observe(const uint8_t* bytes, size_t n) {
  const uint32_t now_ms =
      static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                std::chrono::steady_clock::now().time_since_epoch())
                                .count());
  for (size_t i = 0; i < n; ++i) {
    if (!parser_.feed(bytes[i], now_ms)) continue;
    const uint8_t* rf = nullptr;
    size_t rf_n = 0;
    if (core::link::rf_payload(parser_.data(), parser_.size(), &rf, &rf_n) != core::Status::kOk) {
      continue;
    }
    core::link::Message msg;
    core::link::MessageReject why;
    if (core::link::decode_message(rf, rf_n, &msg, &why) != core::Status::kOk) continue;
    if (msg.type == core::link::MessageType::kYawSetpoint && tap_) tap_(msg);
  }
}

size_t FaultyLinkPort::read(uint8_t* out, size_t capacity) {
  size_t n = 0;
  if (!replay_.empty()) {
    n = std::min(capacity, replay_.size());
    std::copy(replay_.begin(), replay_.begin() + static_cast<std::ptrdiff_t>(n), out);
    replay_.erase(replay_.begin(), replay_.begin() + static_cast<std::ptrdiff_t>(n));
  } else {
    n = inner_.read(out, capacity);
    if (n == 0) return 0;
    switch (fault_) {
      case LinkFault::kNone: break;
      case LinkFault::kSilence: stats_.silenced += n; return 0;
      case LinkFault::kDuplicate:
        if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < 0.3) {
          replay_.insert(replay_.end(), out, out + n);
          stats_.duplicated += n;
        }
        break;
      case LinkFault::kCorrupt:
      case LinkFault::kDrop: n = spoil(out, n); break;
    }
  }
  observe(out, n);
  return n;
}

size_t FaultyLinkPort::write(const uint8_t* data, size_t n) {
  if (fault_ == LinkFault::kNone || fault_ == LinkFault::kDuplicate) return inner_.write(data, n);
  if (fault_ == LinkFault::kSilence) {
    stats_.silenced += n;
    return n;  // taken, never delivered
  }
  std::vector<uint8_t> copy(data, data + n);
  const size_t kept = spoil(copy.data(), copy.size());
  if (kept > 0) (void)inner_.write(copy.data(), kept);
  return n;
}

}  // namespace simproc
}  // namespace pasillo
