// FaultyLinkPort: the injection on reads (gateway -> firmware) and writes
// (firmware -> gateway); the tap parses the delivered bytes as the firmware does.
#include "components/sim/link_faults.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "core/link/xbee_api.hpp"

namespace pasillo {
namespace simproc {

namespace {

uint32_t steady_ms() {
  return static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
}

}  // namespace

FaultyLinkPort::FaultyLinkPort(firmware::hal::SciPort& inner, uint64_t seed, SetpointTap tap,
                               const core::link::SigningConfig& signing)
    : inner_(inner), rng_(seed), tap_(std::move(tap)), signer_(signing) {}

void FaultyLinkPort::set_fault(LinkFault fault) {
  if (fault == LinkFault::kReplay && fault_ != LinkFault::kReplay) {
    // The attacker replays what it heard from kReplayDelayMs ago onwards, at its pace.
    const uint32_t now = steady_ms();
    replay_start_ms_ = now;
    replaying_.clear();
    for (const Heard& h : heard_) {
      if (static_cast<int32_t>(now - h.at_ms) <= static_cast<int32_t>(kReplayDelayMs)) {
        replaying_.push_back(h);
      }
    }
  }
  if (fault != LinkFault::kReplay) replaying_.clear();
  fault_ = fault;
}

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

void FaultyLinkPort::remember(const uint8_t* bytes, size_t n, uint32_t now_ms) {
  heard_.push_back(Heard{now_ms, std::vector<uint8_t>(bytes, bytes + n)});
  while (!heard_.empty() && static_cast<int32_t>(now_ms - heard_.front().at_ms) >
                                static_cast<int32_t>(kReplayDelayMs + 1000u)) {
    heard_.pop_front();
  }
}

size_t FaultyLinkPort::replay(uint8_t* out, size_t capacity, uint32_t now_ms) {
  // A chunk heard at t is replayed at t + (the attack's start - the first chunk's time).
  if (replaying_.empty()) return 0;
  const uint32_t first_ms = replay_start_ms_ - kReplayDelayMs;
  Heard& next = replaying_.front();
  if (static_cast<int32_t>((next.at_ms - first_ms) - (now_ms - replay_start_ms_)) > 0) return 0;
  const size_t n = std::min(capacity, next.bytes.size());
  std::copy(next.bytes.begin(), next.bytes.begin() + static_cast<std::ptrdiff_t>(n), out);
  next.bytes.erase(next.bytes.begin(), next.bytes.begin() + static_cast<std::ptrdiff_t>(n));
  if (next.bytes.empty()) replaying_.pop_front();
  stats_.replayed += n;
  return n;
}

void FaultyLinkPort::observe(const uint8_t* bytes, size_t n) {
  const uint32_t now_ms = steady_ms();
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
    // What the firmware may act on: on a signed link only the authentic, fresh messages.
    if (!signer_.accept(rf, rf_n, &why)) {
      if (msg.type == core::link::MessageType::kYawSetpoint) ++stats_.setpoints_refused;
      continue;
    }
    if (msg.type == core::link::MessageType::kYawSetpoint && tap_) tap_(msg);
  }
}

size_t FaultyLinkPort::read(uint8_t* out, size_t capacity) {
  const uint32_t now_ms = steady_ms();
  size_t n = 0;
  if (!duplicate_.empty()) {
    n = std::min(capacity, duplicate_.size());
    std::copy(duplicate_.begin(), duplicate_.begin() + static_cast<std::ptrdiff_t>(n), out);
    duplicate_.erase(duplicate_.begin(), duplicate_.begin() + static_cast<std::ptrdiff_t>(n));
  } else {
    n = inner_.read(out, capacity);
    if (n > 0 && fault_ != LinkFault::kReplay) remember(out, n, now_ms);
    switch (fault_) {
      case LinkFault::kNone: break;
      case LinkFault::kSilence: stats_.silenced += n; return 0;
      case LinkFault::kReplay:
        stats_.silenced += n;  // the live bytes are jammed
        n = replay(out, capacity, now_ms);
        break;
      case LinkFault::kDuplicate:
        if (n > 0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < 0.3) {
          duplicate_.insert(duplicate_.end(), out, out + n);
          stats_.duplicated += n;
        }
        break;
      case LinkFault::kCorrupt:
      case LinkFault::kDrop: n = spoil(out, n); break;
    }
    if (n == 0) return 0;
  }
  observe(out, n);
  return n;
}

size_t FaultyLinkPort::write(const uint8_t* data, size_t n) {
  if (fault_ == LinkFault::kNone || fault_ == LinkFault::kDuplicate ||
      fault_ == LinkFault::kReplay) {
    return inner_.write(data, n);  // the attacker only speaks to the firmware
  }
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
