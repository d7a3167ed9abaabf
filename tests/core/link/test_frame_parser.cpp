// FrameParser behaviour: escaping, resynchronisation, timeouts, rejections
// by reason, garbage runs, byte accounting and encoder limits.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "link_test_util.hpp"

using namespace link_test;

namespace {

using plink::ApiMode;
using plink::FrameReject;

uint32_t rejected(const plink::FrameParser& p, FrameReject r) {
  return p.stats().rejected[static_cast<size_t>(r)];
}

const std::vector<uint8_t> kAtNj = from_hex("08 52 4E 4A");  // 7E 00 04 08 52 4E 4A 0D

TEST(FrameEncode, EscapesLengthDataAndChecksumInModeTwo) {
  // Data chosen so that length (0x11), data and checksum all need escaping.
  std::vector<uint8_t> data(0x11, 0x00);
  data[0] = 0x7E;
  data[1] = 0x7D;
  data[2] = 0x13;
  data[3] = 0x11;
  // sum = 0x7E+0x7D+0x13+0x11 = 0x11F -> 0x1F; choose last byte so checksum = 0x7E.
  data[16] = static_cast<uint8_t>(0xFFu - 0x7Eu - 0x1Fu);
  ASSERT_EQ(plink::xbee_checksum(data.data(), data.size()), 0x7Eu);
  const auto wire = frame(data, ApiMode::kEscaped);
  EXPECT_EQ(to_hex(wire),
            "7E 00 7D 31 7D 5E 7D 5D 7D 33 7D 31 00 00 00 00 00 00 00 00 00 00 00 00 62 7D 5E");
  const auto raw = frame(data, ApiMode::kUnescaped);
  EXPECT_EQ(raw.size(), 1u + 2u + data.size() + 1u);
  for (ApiMode mode : {ApiMode::kEscaped, ApiMode::kUnescaped}) {
    plink::FrameParser p(mode);
    const auto frames = feed_all(&p, frame(data, mode));
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], data);
  }
}

TEST(FrameEncode, Limits) {
  uint8_t data[plink::kMaxFrameData + 1] = {};
  uint8_t out[plink::kMaxEncodedFrame];
  size_t n = 99;
  EXPECT_EQ(plink::encode_frame(data, 0, ApiMode::kEscaped, out, sizeof(out), &n),
            Status::kInvalidArgument);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(
      plink::encode_frame(data, plink::kMaxFrameData + 1, ApiMode::kEscaped, out, sizeof(out), &n),
      Status::kInvalidArgument);
  // Worst case: every byte escaped fits in kMaxEncodedFrame.
  uint8_t all7e[plink::kMaxFrameData];
  for (auto& b : all7e) b = 0x7E;
  EXPECT_EQ(plink::encode_frame(all7e, sizeof(all7e), ApiMode::kEscaped, out, sizeof(out), &n),
            Status::kOk);
  EXPECT_LE(n, plink::kMaxEncodedFrame);
  EXPECT_EQ(plink::encode_frame(all7e, sizeof(all7e), ApiMode::kEscaped, out, n - 1, &n),
            Status::kBufferTooSmall);
  plink::FrameParser p;
  size_t got = 0;
  ASSERT_EQ(plink::encode_frame(all7e, sizeof(all7e), ApiMode::kEscaped, out, sizeof(out), &n),
            Status::kOk);
  for (size_t i = 0; i < n; ++i) got += p.feed(out[i], 0) ? 1u : 0u;
  EXPECT_EQ(got, 1u);
  EXPECT_EQ(p.size(), plink::kMaxFrameData);
}

TEST(FrameParser, InterruptedFrameRestartsOnSevenE) {
  for (ApiMode mode : {ApiMode::kEscaped, ApiMode::kUnescaped}) {
    plink::FrameParser p(mode);
    // Mode 2: a 7E anywhere interrupts; mode 1: only where the length high byte belongs.
    std::vector<uint8_t> bytes =
        mode == ApiMode::kEscaped ? from_hex("7E 00 04 08 52") : from_hex("7E");
    const auto good = frame(kAtNj, mode);
    bytes.insert(bytes.end(), good.begin(), good.end());
    const auto frames = feed_all(&p, bytes);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], kAtNj);
    EXPECT_EQ(rejected(p, FrameReject::kInterrupted), 1u);
    EXPECT_EQ(p.last_reject(), FrameReject::kInterrupted);
    EXPECT_EQ(p.stats().discarded_bytes, mode == ApiMode::kEscaped ? 5u : 1u);
    EXPECT_EQ(p.stats().good_bytes, good.size());
  }
}

TEST(FrameParser, ModeOneReplaysFrameSwallowedByTruncatedOne) {
  // A truncated frame followed at once by a good one: the good frame's 7E is
  // taken as data, the checksum fails, the parser replays from that 7E.
  plink::FrameParser p(ApiMode::kUnescaped);
  auto bytes = from_hex("7E 00 10 90 00 13 A2");
  const auto good = frame(kAtNj, ApiMode::kUnescaped);
  for (int i = 0; i < 3; ++i) bytes.insert(bytes.end(), good.begin(), good.end());
  const auto frames = feed_all(&p, bytes);
  // Frame 1 and part of frame 2 are eaten by the truncated frame's 16-byte
  // count; the replay recovers frame 1 and resumes frame 2.
  EXPECT_EQ(frames.size(), 3u);
  for (const auto& f : frames) EXPECT_EQ(f, kAtNj);
  EXPECT_EQ(p.pending_bytes(), 0u);
  EXPECT_EQ(p.stats().good_bytes + p.stats().discarded_bytes, bytes.size());
  EXPECT_GE(rejected(p, FrameReject::kChecksum), 1u);
}

TEST(FrameParser, ModeOneReplayBacklogGivesOneFramePerFeed) {
  // A 20-byte count swallows two whole frames A and B; its checksum fails,
  // the replay recovers A at once and B on the next feed().
  plink::FrameParser p(ApiMode::kUnescaped);
  const auto a = frame(kAtNj, ApiMode::kUnescaped);
  const std::vector<uint8_t> at_b = from_hex("08 00 4E 4A");
  const auto b = frame(at_b, ApiMode::kUnescaped);
  auto bytes = from_hex("7E 00 14");
  bytes.insert(bytes.end(), a.begin(), a.end());
  bytes.insert(bytes.end(), b.begin(), b.end());
  for (uint8_t x : from_hex("01 02 03 04 05")) bytes.push_back(x);
  ASSERT_EQ(bytes.size(), 3u + 20u + 1u);
  for (size_t i = 0; i + 1 < bytes.size(); ++i) ASSERT_FALSE(p.feed(bytes[i], 0)) << i;
  ASSERT_TRUE(p.feed(bytes.back(), 0));
  EXPECT_EQ(std::vector<uint8_t>(p.data(), p.data() + p.size()), kAtNj);
  EXPECT_EQ(p.pending_bytes(), b.size() + 5u);
  ASSERT_TRUE(p.feed(0x00, 1));
  EXPECT_EQ(std::vector<uint8_t>(p.data(), p.data() + p.size()), at_b);
  EXPECT_FALSE(p.feed(0x00, 2));
  EXPECT_EQ(p.pending_bytes(), 0u);
  EXPECT_EQ(p.stats().good, 2u);
  EXPECT_EQ(p.stats().good_bytes + p.stats().discarded_bytes, bytes.size() + 2u);
  EXPECT_EQ(p.stats().rejected[static_cast<size_t>(FrameReject::kChecksum)], 1u);
}

TEST(FrameParser, ChecksumLengthAndBadEscape) {
  plink::FrameParser p(ApiMode::kEscaped);
  EXPECT_TRUE(feed_all(&p, from_hex("7E 00 04 08 52 4E 4A 0E")).empty());
  EXPECT_EQ(rejected(p, FrameReject::kChecksum), 1u);
  EXPECT_TRUE(feed_all(&p, from_hex("7E 00 00")).empty());
  EXPECT_TRUE(feed_all(&p, from_hex("7E 00 81")).empty());
  EXPECT_EQ(rejected(p, FrameReject::kLength), 2u);
  EXPECT_TRUE(feed_all(&p, from_hex("7E 00 04 7D 41")).empty());  // 0x41^0x20 = 0x61: never escaped
  EXPECT_EQ(rejected(p, FrameReject::kBadEscape), 1u);
  EXPECT_EQ(p.last_reject(), FrameReject::kBadEscape);
  // The 0x41 after the bad escape ends the frame; nothing else is lost.
  EXPECT_EQ(p.stats().total_rejected(), 4u);
  EXPECT_EQ(p.stats().discarded_bytes, 8u + 3u + 3u + 5u);
  EXPECT_EQ(feed_all(&p, frame(kAtNj, ApiMode::kEscaped)).size(), 1u);
}

TEST(FrameParser, GarbageIsCountedPerRun) {
  plink::FrameParser p(ApiMode::kEscaped);
  auto bytes = from_hex("01 02 03");
  const auto good = frame(kAtNj, ApiMode::kEscaped);
  bytes.insert(bytes.end(), good.begin(), good.end());
  bytes.push_back(0x55);
  bytes.push_back(0x56);
  bytes.insert(bytes.end(), good.begin(), good.end());
  EXPECT_EQ(feed_all(&p, bytes).size(), 2u);
  EXPECT_EQ(rejected(p, FrameReject::kGarbage), 2u);
  EXPECT_EQ(p.stats().discarded_bytes, 5u);
  EXPECT_EQ(p.stats().good, 2u);
  EXPECT_STREQ(plink::frame_reject_name(FrameReject::kGarbage), "garbage");
}

TEST(FrameParser, TimeoutDropsPartialFrameInFeedAndPoll) {
  const auto good = frame(kAtNj, ApiMode::kEscaped);
  {
    plink::FrameParser p(ApiMode::kEscaped, 50);
    for (size_t i = 0; i < 4; ++i) EXPECT_FALSE(p.feed(good[i], 1000));
    EXPECT_FALSE(p.poll(1050));  // exactly the timeout: still waiting
    EXPECT_TRUE(p.poll(1051));
    EXPECT_FALSE(p.poll(1052));  // nothing left to drop
    EXPECT_EQ(rejected(p, FrameReject::kTimeout), 1u);
    EXPECT_EQ(p.stats().discarded_bytes, 4u);
  }
  {
    // Timeout noticed by feed() before the late byte: the tail becomes garbage.
    plink::FrameParser p(ApiMode::kEscaped, 50);
    for (size_t i = 0; i < 4; ++i) p.feed(good[i], 0xFFFFFFF0u);  // clock wraps
    for (size_t i = 4; i < good.size(); ++i) EXPECT_FALSE(p.feed(good[i], 0x00000100u));
    EXPECT_EQ(rejected(p, FrameReject::kTimeout), 1u);
    EXPECT_EQ(rejected(p, FrameReject::kGarbage), 1u);
    // Slow but within the timeout, across the wrap: accepted.
    size_t n = 0;
    for (size_t i = 0; i < good.size(); ++i) {
      n += p.feed(good[i], 0xFFFFFFE0u + static_cast<uint32_t>(i) * 40u) ? 1u : 0u;
    }
    EXPECT_EQ(n, 1u);
  }
}

TEST(FrameParser, ResetForgetsPartialFrameAndCounters) {
  plink::FrameParser p(ApiMode::kUnescaped);
  feed_all(&p, from_hex("11 7E 00 04 08"));
  p.reset();
  EXPECT_EQ(p.stats().total_rejected(), 0u);
  EXPECT_EQ(p.stats().discarded_bytes, 0u);
  EXPECT_EQ(p.mode(), ApiMode::kUnescaped);
  EXPECT_EQ(feed_all(&p, frame(kAtNj, ApiMode::kUnescaped)).size(), 1u);
}

TEST(FrameParser, RejectNamesAreDistinct) {
  std::vector<std::string> names;
  for (size_t i = 0; i < plink::kFrameRejectCount; ++i) {
    names.emplace_back(plink::frame_reject_name(static_cast<FrameReject>(i)));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"checksum", "length", "interrupted", "timeout",
                                             "bad_escape", "garbage"}));
}

}  // namespace
