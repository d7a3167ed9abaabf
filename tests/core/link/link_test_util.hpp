// Helpers shared by the link tests: hex strings, feeding a parser, sample messages.
#ifndef PASILLO_TESTS_CORE_LINK_LINK_TEST_UTIL_HPP
#define PASILLO_TESTS_CORE_LINK_LINK_TEST_UTIL_HPP

#include <stdint.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/link/messages.hpp"
#include "core/link/xbee_api.hpp"
#include "core/link/xbee_frame.hpp"

namespace link_test {

namespace plink = pasillo::core::link;
using pasillo::core::Status;

/// "7E 00 04" -> bytes (whitespace ignored).
inline std::vector<uint8_t> from_hex(const std::string& text) {
  std::vector<uint8_t> out;
  std::string digits;
  for (char c : text) {
    if (std::isxdigit(static_cast<unsigned char>(c)) != 0) digits += c;
  }
  for (size_t i = 0; i + 1 < digits.size(); i += 2) {
    out.push_back(static_cast<uint8_t>(std::stoul(digits.substr(i, 2), nullptr, 16)));
  }
  return out;
}

/// Bytes -> "7E 00 04".
inline std::string to_hex(const uint8_t* data, size_t n) {
  std::string out;
  char buf[4];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%02X", data[i]);
    if (i != 0) out += ' ';
    out += buf;
  }
  return out;
}
inline std::string to_hex(const std::vector<uint8_t>& v) {
  return to_hex(v.data(), v.size());
}

/// Frames `data` in `mode`; fails the test on error.
inline std::vector<uint8_t> frame(const std::vector<uint8_t>& data, plink::ApiMode mode) {
  std::vector<uint8_t> out(plink::kMaxEncodedFrame);
  size_t n = 0;
  if (plink::encode_frame(data.data(), data.size(), mode, out.data(), out.size(), &n) !=
      Status::kOk) {
    return {};
  }
  out.resize(n);
  return out;
}

/// Feeds every byte at `now_ms`; returns the data of each good frame.
inline std::vector<std::vector<uint8_t>> feed_all(plink::FrameParser* p,
                                                  const std::vector<uint8_t>& bytes,
                                                  uint32_t now_ms = 0) {
  std::vector<std::vector<uint8_t>> frames;
  for (uint8_t b : bytes) {
    if (p->feed(b, now_ms)) frames.emplace_back(p->data(), p->data() + p->size());
  }
  return frames;
}

inline std::vector<uint8_t> encode(const plink::Message& m) {
  std::vector<uint8_t> out(plink::kMaxRfPayload);
  size_t n = 0;
  if (plink::encode_message(m, out.data(), out.size(), &n) != Status::kOk) return {};
  out.resize(n);
  return out;
}

/// A float from its IEEE-754 bits (test side, independent of the core helper).
inline float f32(uint32_t bits) {
  float v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

}  // namespace link_test

#endif  // PASILLO_TESTS_CORE_LINK_LINK_TEST_UTIL_HPP
