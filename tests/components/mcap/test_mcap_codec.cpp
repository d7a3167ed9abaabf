// The MCAP writer and reader together: byte-for-byte round trips with each
// compression, recovery of a file cut at every byte across its last chunk, a
// flushed file read while the writer is still open, and corruption found by
// the CRCs and the index checks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/writer.hpp"
#include "tests/components/mcap/mcap_sample.hpp"

namespace pasillo {
namespace mcap {
namespace {

using mcap_test::SampleMessage;
using mcap_test::write_sample;

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A path of this process and test: CTest runs the tests as parallel processes.
std::string temp_path(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string id = test != nullptr ? test->name() : "none";
  for (char& c : id) {
    if (c == '/') c = '_';  // parameterised tests: "Name/param"
  }
  return ::testing::TempDir() + "pasillo-mcap-" + std::to_string(::getpid()) + "-" + id + "-" +
         name;
}

void expect_same(const std::vector<RecordedMessage>& got, const std::vector<SampleMessage>& want,
                 std::size_t count) {
  ASSERT_EQ(got.size(), count);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(got[i].channel_id, want[i].channel_id) << i;
    EXPECT_EQ(got[i].sequence, want[i].sequence) << i;
    EXPECT_EQ(got[i].log_time, want[i].log_time) << i;
    EXPECT_EQ(got[i].publish_time, want[i].publish_time) << i;
    EXPECT_EQ(got[i].data, want[i].data) << i;
  }
}

class McapRoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(McapRoundTrip, EveryMessageBackByteForByte) {
  const std::string path =
      temp_path(std::string("round_") + compression_name(GetParam()) + ".mcap");
  McapWriter writer;
  const auto written = write_sample(writer, path, GetParam(), 4096, 900);
  ASSERT_EQ(written.size(), 900u) << writer.error();

  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();
  EXPECT_EQ(reader.header().profile, "ros2");
  EXPECT_EQ(reader.header().library, "pasillo");
  ASSERT_TRUE(reader.has_summary());
  const std::vector<std::string> problems = reader.check();
  EXPECT_TRUE(problems.empty()) << problems.front();
  expect_same(reader.messages(), written, written.size());
  expect_same(reader.scanned_messages(), written, written.size());
  // Log-time order: channel 3's messages come before the one written just ahead of them.
  const auto by_time = reader.messages(MessageOrder::kLogTime);
  ASSERT_EQ(by_time.size(), written.size());
  for (std::size_t i = 1; i < by_time.size(); ++i) {
    EXPECT_LE(by_time[i - 1].log_time, by_time[i].log_time);
  }
  EXPECT_NE(by_time[4].log_time, reader.messages()[4].log_time);

  ASSERT_EQ(reader.channels().size(), 3u);
  const Channel& scan = reader.channels().at(1);
  EXPECT_EQ(scan.topic, "rt/scan");
  EXPECT_EQ(scan.message_encoding, "cdr");
  EXPECT_EQ(scan.metadata.at("offered_qos_profiles"), mcap_test::offered_qos_yaml());
  const Schema& scan_schema = reader.schemas().at(scan.schema_id);
  EXPECT_EQ(scan_schema.name, "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(scan_schema.encoding, "ros2msg");
  EXPECT_EQ(std::string(scan_schema.data.begin(), scan_schema.data.end()),
            mcap_test::laser_scan_definition());
  ASSERT_NE(reader.statistics(), nullptr);
  EXPECT_EQ(reader.statistics()->message_count, 900u);
  EXPECT_EQ(reader.statistics()->channel_message_counts.at(3), 300u);
  EXPECT_GT(reader.chunk_indexes().size(), 10u);
  EXPECT_EQ(reader.chunk_indexes().front().compression, compression_name(GetParam()));
  EXPECT_EQ(reader.unreadable_bytes(), 0u);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd,
                                           Compression::kLz4),
                         [](const ::testing::TestParamInfo<Compression>& p) {
                           return std::string(
                               p.param == Compression::kNone ? "none" : compression_name(p.param));
                         });

// Cut at every byte from the start of the last chunk to the end of the file:
// exactly the messages of the complete chunks, never a crash.
TEST_P(McapRoundTrip, CutFileGivesTheCompleteChunks) {
  const std::string path = temp_path(std::string("cut_") + compression_name(GetParam()) + ".mcap");
  McapWriter writer;
  const auto written = write_sample(writer, path, GetParam(), 2048, 240);
  ASSERT_EQ(written.size(), 240u) << writer.error();
  const Bytes file = read_file(path);
  McapReader whole;
  ASSERT_TRUE(whole.open(path));
  const std::vector<ChunkIndex> chunks = whole.chunk_indexes();
  ASSERT_GE(chunks.size(), 3u);
  // Messages per chunk, in file order.
  std::vector<std::size_t> complete_after;  // messages in chunks 0..k
  std::size_t total = 0;
  for (const ChunkIndex& c : chunks) {
    for (const auto& m : whole.messages()) total += m.chunk_offset == c.chunk_start_offset;
    complete_after.push_back(total);
  }
  ASSERT_EQ(total, written.size());
  const uint64_t last = chunks.back().chunk_start_offset;
  const uint64_t last_end = last + chunks.back().chunk_length;
  for (uint64_t cut = last; cut < file.size(); ++cut) {
    McapReader reader;
    ASSERT_TRUE(
        reader.open_bytes(Bytes(file.begin(), file.begin() + static_cast<long>(cut)), "cut"));
    const std::size_t expected = cut < last_end ? complete_after[chunks.size() - 2] : total;
    const auto got = reader.messages();
    expect_same(got, written, expected);
    if (::testing::Test::HasFailure()) FAIL() << "cut at " << cut;
    EXPECT_FALSE(reader.check().empty()) << "cut at " << cut;
    if (cut < last_end) {
      EXPECT_EQ(reader.unreadable_bytes(), cut - last) << cut;
    }
  }
  std::remove(path.c_str());
}

TEST(McapWriter, FlushLeavesAReadableFile) {
  const std::string path = temp_path("flushed.mcap");
  McapWriter writer;
  const auto written = write_sample(writer, path, Compression::kZstd, 1 << 20, 50, false);
  ASSERT_EQ(written.size(), 50u) << writer.error();
  ASSERT_TRUE(writer.flush(true)) << writer.error();
  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();  // as a process killed now would leave it
  EXPECT_FALSE(reader.has_summary());
  expect_same(reader.messages(), written, 50);
  EXPECT_EQ(reader.unreadable_bytes(), 0u);
  ASSERT_TRUE(writer.close());
  ASSERT_TRUE(reader.open(path));
  EXPECT_TRUE(reader.check().empty());
  std::remove(path.c_str());
}

TEST(McapWriter, NeverOverwrites) {
  const std::string path = temp_path("exists.mcap");
  { std::ofstream(path) << "x"; }
  McapWriter writer;
  EXPECT_FALSE(writer.open(path));
  EXPECT_NE(writer.error().find(path + ": cannot create: File exists"), std::string::npos)
      << writer.error();
  std::remove(path.c_str());
}

TEST(McapReader, NotAnMcapFileIsOneLine) {
  McapReader reader;
  EXPECT_FALSE(reader.open_bytes(Bytes{'h', 'e', 'l', 'l', 'o'}, "x.mcap"));
  EXPECT_EQ(reader.error(), "x.mcap: offset 0: not an MCAP file (no magic)");
  EXPECT_FALSE(reader.open("/nonexistent/x.mcap"));
  EXPECT_EQ(reader.error(), "/nonexistent/x.mcap: cannot open: No such file or directory");
}

// Strings from the file (here a compression name) cannot break a problem's line
// (found by fuzz_mcap_reader).
TEST(McapReader, ProblemsStayOneLine) {
  Bytes file(kMagic, kMagic + 8);
  append_record(file, Header{"ros2", "x"});
  const uint8_t records[1] = {0};
  append_record(file, ChunkView{0, 0, 1, 0, "x\ny", records, 1});
  McapReader reader;
  ASSERT_TRUE(reader.open_bytes(file, "f.mcap"));
  const auto problems = reader.check();
  ASSERT_FALSE(problems.empty());
  bool found = false;
  for (const auto& line : problems) {
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;
    found = found || line == "f.mcap: offset 30: unsupported compression \"x?y\"";
  }
  EXPECT_TRUE(found) << problems.front();
}

// One corrupted byte, found by the CRC that covers it.
class McapCorruption : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = temp_path("corrupt.mcap");
    McapWriter writer;
    written_ = write_sample(writer, path_, Compression::kNone, 2048, 120);
    ASSERT_EQ(written_.size(), 120u);
    file_ = read_file(path_);
    McapReader reader;
    ASSERT_TRUE(reader.open(path_));
    chunks_ = reader.chunk_indexes();
    std::remove(path_.c_str());
  }
  std::vector<std::string> problems_after(std::size_t offset, uint8_t value,
                                          std::size_t* messages = nullptr) {
    Bytes bad = file_;
    bad[offset] = value;
    McapReader reader;
    EXPECT_TRUE(reader.open_bytes(bad, "bad.mcap"));
    if (messages) *messages = reader.scanned_messages().size();
    return reader.check();
  }
  static bool any_has(const std::vector<std::string>& lines, const std::string& what) {
    for (const auto& l : lines) {
      if (l.find(what) != std::string::npos) return true;
    }
    return false;
  }
  std::string path_;
  std::vector<SampleMessage> written_;
  Bytes file_;
  std::vector<ChunkIndex> chunks_;
};

TEST_F(McapCorruption, ChunkCrc) {
  const ChunkIndex& c = chunks_[1];
  const std::size_t at = static_cast<std::size_t>(c.chunk_start_offset + c.chunk_length - 3);
  std::size_t messages = 0;
  const auto problems = problems_after(at, static_cast<uint8_t>(file_[at] ^ 0x40), &messages);
  EXPECT_TRUE(
      any_has(problems, "bad.mcap: offset " + std::to_string(c.chunk_start_offset) + ": chunk CRC"))
      << problems.front();
  EXPECT_TRUE(any_has(problems, "data section CRC"));
  EXPECT_LT(messages, written_.size());  // that chunk's messages are not given
}

TEST_F(McapCorruption, DataSectionCrc) {
  const std::size_t at = 8 + 9 + 4;  // inside the Header's profile string
  const auto problems = problems_after(at, 'X');
  ASSERT_FALSE(problems.empty());
  EXPECT_TRUE(any_has(problems, "data section CRC")) << problems.front();
}

TEST_F(McapCorruption, SummaryCrc) {
  const std::size_t footer = file_.size() - 8 - 29;
  const uint64_t summary_start = load_u64(file_.data() + footer + 9);
  const auto problems = problems_after(static_cast<std::size_t>(summary_start + 20), 0x7F);
  EXPECT_TRUE(any_has(problems, "summary CRC")) << (problems.empty() ? "" : problems.front());
}

TEST_F(McapCorruption, MessageIndexPointingElsewhere) {
  const ChunkIndex& c = chunks_[0];
  const uint64_t index = c.message_index_offsets.at(1);
  const std::size_t entry_offset = static_cast<std::size_t>(index + 9 + 2 + 4 + 8);
  const auto problems = problems_after(entry_offset, static_cast<uint8_t>(file_[entry_offset] + 1));
  EXPECT_TRUE(any_has(problems,
                      "bad.mcap: offset " + std::to_string(c.chunk_start_offset) + ": channel 1: "))
      << problems.back();
  EXPECT_TRUE(any_has(problems, "Message Index"));
}

}  // namespace
}  // namespace mcap
}  // namespace pasillo
