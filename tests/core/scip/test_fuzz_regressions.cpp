// Inputs found by fuzz_scip_parser, replayed with the invariants the fuzzer checks.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/scip/parser.hpp"
#include "scip_test_util.hpp"

namespace scip = pasillo::core::scip;

namespace {

// Feeds `bytes`, then finish(); checks every rejection's offsets and the counters.
void replay(const std::string& bytes) {
  std::vector<uint32_t> storage(700);
  scip::ScipParser p(storage.data(), storage.size());
  uint32_t frames = 0, rejections = 0;
  auto check = [&](scip::ParseEvent ev) {
    if (ev == scip::ParseEvent::kFrame) {
      ++frames;
      EXPECT_EQ(p.frame().start_offset + p.frame().length, p.offset());
      EXPECT_LE(p.frame().count, p.range_capacity());
    } else if (ev == scip::ParseEvent::kRejected) {
      ++rejections;
      EXPECT_GE(p.rejection().line_offset, p.rejection().start_offset);
      EXPECT_LE(p.rejection().start_offset, p.offset());
      EXPECT_LE(p.rejection().line_offset, p.offset());
    }
  };
  for (char c : bytes) check(p.feed(static_cast<uint8_t>(static_cast<unsigned char>(c))));
  check(p.finish());
  EXPECT_EQ(p.stats().frames_good, frames);
  EXPECT_EQ(p.stats().rejected_total(), rejections);
  EXPECT_EQ(p.stats().bytes, bytes.size());
}

}  // namespace

// crash-b2af43bd: a frame started by an echo glued after garbage, cut by the end
// of input; finish() reported the glued line's start, before the frame's start.
TEST(ScipFuzzRegression, FinishAfterGluedEchoReportsOffsetsInOrder) {
  static const char kInput[] =
      "G08MS0044072500000\n00P\n\nMS0044072500000\n99bxx\0\xffMSGS00000C00900\n00P\n00011\n"
      "00010203MD00100040001\n05\n99b\n00077\n000ITIc8b<]MS0044072500000\n";
  const std::string input(kInput, sizeof(kInput) - 1);
  replay(input);
  std::vector<uint32_t> storage(700);
  scip::ScipParser p(storage.data(), storage.size());
  for (char c : input) p.feed(static_cast<uint8_t>(static_cast<unsigned char>(c)));
  ASSERT_EQ(p.finish(), scip::ParseEvent::kRejected);
  EXPECT_EQ(p.rejection().reason, scip::RejectReason::kTruncated);
  EXPECT_EQ(p.rejection().start_offset, input.size() - 16u);
  EXPECT_EQ(p.rejection().line_offset, input.size());
}

// crash-e949037c: an echo that passed as the last data line was reinterpreted
// when a status line followed; its end < start made accept_status reject too,
// so one byte produced two rejections and the counters disagreed with events.
TEST(ScipFuzzRegression, CrashFileReinterpretedEchoWithEndBeforeStart) {
  const std::string dir = PASILLO_SCIP_TEST_DIR;  // __FILE__ is relative in a build under the tree
  std::ifstream in(dir + "/fuzz_crashes/crash-e949037c129ff36c3079f3708d73efb58f8294ec",
                   std::ios::binary);
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  replay(ss.str());
}

TEST(ScipFuzzRegression, ReinterpretedEchoWithEndBeforeStartGivesOneEventPerByte) {
  const std::string prefix = "MS0725004400000;abcd";
  const std::string echo = prefix + scip_test::cs(prefix);
  const std::string a =
      scip_test::scan_frame("MS0044072500000", "99", 1, scip_test::make_values(682, 4095, 1), 2);
  const std::string cut = a.substr(0, 16u + 4u + 6u + 66u * 21u);
  const std::string bad = echo + "\n99b\n00000\n\n";
  const std::string b =
      scip_test::scan_frame("MS0044072500000", "99", 2, scip_test::make_values(682, 4095, 2), 2);
  replay(cut + bad + b);
  std::vector<uint32_t> storage(700);
  scip::ScipParser p(storage.data(), storage.size());
  std::vector<scip_test::Event> ev;
  scip_test::feed_all(p, cut + bad + b, &ev);
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].rejection.reason, scip::RejectReason::kTruncated);
  EXPECT_EQ(ev[0].rejection.start_offset, 0u);
  EXPECT_EQ(ev[1].rejection.reason, scip::RejectReason::kMalformed);
  EXPECT_EQ(ev[1].rejection.line, scip::LineKind::kStatus);
  EXPECT_EQ(ev[1].rejection.start_offset, cut.size());
  ASSERT_EQ(ev[2].kind, scip::ParseEvent::kFrame);
  EXPECT_EQ(ev[2].frame.start_offset, cut.size() + bad.size());
  EXPECT_EQ(p.stats().rejected_total(), 2u);
}
