// Attachment and Metadata records: written between chunks and indexed in the
// summary, listed and fetched through the summary and through the linear scan,
// and every planted fault (attachment CRC, attachment and metadata indexes,
// statistics) found by check().
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/writer.hpp"
#include "tests/components/mcap/mcap_sample.hpp"
#include "tests/components/mcap/mcap_test_files.hpp"

namespace pasillo {
namespace mcap {
namespace {

using mcap_test::scratch_path;

const std::string kNavigatorYaml = "navigator:\n  method: nd\n  safety_distance_m: 0.6\n";
const std::string kFilterYaml = "filter:\n  median_half_window: 2\n";

Bytes bytes_of(const std::string& s) {
  return Bytes(s.begin(), s.end());
}

// The sample with two configuration files attached and a metadata record,
// between chunks; closed when `close`.
std::string write_with_attachments(McapWriter& writer, const std::string& name, bool close) {
  const std::string path = scratch_path(name);
  auto written = mcap_test::write_sample(writer, path, Compression::kZstd, 2048, 60, false);
  EXPECT_EQ(written.size(), 60u) << writer.error();
  EXPECT_TRUE(writer.add_attachment("config/navigator.yaml", "application/yaml", 111, 100,
                                    bytes_of(kNavigatorYaml)));
  EXPECT_TRUE(writer.add_metadata("pasillo", {{"version", "0.14"}, {"host", "bench"}}));
  for (uint32_t i = 60; i < 120; ++i) {
    const auto m = mcap_test::sample_message(i);
    EXPECT_TRUE(writer.write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(),
                             m.data.size()));
  }
  EXPECT_TRUE(writer.add_attachment("config/filter.yaml", "application/yaml", 222, 200,
                                    bytes_of(kFilterYaml)));
  if (close) {
    EXPECT_TRUE(writer.close()) << writer.error();
  }
  return path;
}

void expect_listed(McapReader& reader, const std::vector<AttachmentIndex>& attachments,
                   const std::vector<MetadataIndex>& metadata) {
  ASSERT_EQ(attachments.size(), 2u);
  EXPECT_EQ(attachments[0].name, "config/navigator.yaml");
  EXPECT_EQ(attachments[0].media_type, "application/yaml");
  EXPECT_EQ(attachments[0].log_time, 111u);
  EXPECT_EQ(attachments[0].create_time, 100u);
  EXPECT_EQ(attachments[0].data_size, kNavigatorYaml.size());
  EXPECT_EQ(attachments[1].name, "config/filter.yaml");
  Attachment a;
  ASSERT_TRUE(reader.read_attachment(attachments[0], a)) << reader.error();
  EXPECT_EQ(std::string(a.data.begin(), a.data.end()), kNavigatorYaml);
  EXPECT_EQ(a.name, "config/navigator.yaml");
  ASSERT_TRUE(reader.read_attachment(attachments[1], a)) << reader.error();
  EXPECT_EQ(std::string(a.data.begin(), a.data.end()), kFilterYaml);
  ASSERT_EQ(metadata.size(), 1u);
  EXPECT_EQ(metadata[0].name, "pasillo");
  Metadata m;
  ASSERT_TRUE(reader.read_metadata(metadata[0], m)) << reader.error();
  EXPECT_EQ(m.name, "pasillo");
  EXPECT_EQ(m.metadata, (StringMap{{"version", "0.14"}, {"host", "bench"}}));
}

TEST(McapAttachments, ListedAndFetchedThroughTheSummary) {
  McapWriter writer;
  const std::string path = write_with_attachments(writer, "attach.mcap", true);
  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();
  ASSERT_TRUE(reader.has_summary());
  expect_listed(reader, reader.attachment_indexes(), reader.metadata_indexes());
  ASSERT_NE(reader.statistics(), nullptr);
  EXPECT_EQ(reader.statistics()->attachment_count, 2u);
  EXPECT_EQ(reader.statistics()->metadata_count, 1u);
  EXPECT_EQ(reader.messages().size(), 120u);
  const auto problems = reader.check();
  EXPECT_TRUE(problems.empty()) << problems.front();
  std::remove(path.c_str());
}

TEST(McapAttachments, FoundByTheScanWithoutSummary) {
  McapWriter writer;
  const std::string path = write_with_attachments(writer, "attach_open.mcap", false);
  ASSERT_TRUE(writer.flush());
  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();
  EXPECT_FALSE(reader.has_summary());
  expect_listed(reader, reader.attachment_indexes(), reader.metadata_indexes());
  EXPECT_EQ(reader.scanned_messages().size(), 120u);
  ASSERT_TRUE(writer.close());
  std::remove(path.c_str());
}

class McapAttachmentFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    McapWriter writer;
    const std::string path = write_with_attachments(writer, "faults.mcap", true);
    file_ = mcap_test::read_whole(path);
    std::remove(path.c_str());
    McapReader reader;
    ASSERT_TRUE(reader.open_bytes(file_, "good.mcap"));
    attachments_ = reader.attachment_indexes();
    metadata_ = reader.metadata_indexes();
    ASSERT_TRUE(reader.check().empty());
  }
  std::vector<std::string> check(const Bytes& bad) {
    McapReader reader;
    EXPECT_TRUE(reader.open_bytes(bad, "bad.mcap"));
    return reader.check();
  }
  static bool any_has(const std::vector<std::string>& lines, const std::string& what) {
    for (const auto& l : lines) {
      if (l.find(what) != std::string::npos) return true;
    }
    return false;
  }
  static std::string all(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
  }
  Bytes file_;
  std::vector<AttachmentIndex> attachments_;
  std::vector<MetadataIndex> metadata_;
};

TEST_F(McapAttachmentFaults, AttachmentCrc) {
  Bytes bad = file_;
  const uint64_t at = attachments_[0].offset + attachments_[0].length - 4 - 3;  // in its data
  bad[at] ^= 0x20;
  const auto problems = check(bad);
  EXPECT_TRUE(any_has(problems, "bad.mcap: offset " + std::to_string(attachments_[0].offset) +
                                    ": attachment \"config/navigator.yaml\": CRC"))
      << all(problems);
  McapReader reader;
  ASSERT_TRUE(reader.open_bytes(bad, "bad.mcap"));
  Attachment a;
  EXPECT_FALSE(reader.read_attachment(reader.attachment_indexes()[0], a));
  EXPECT_NE(reader.error().find("bad.mcap: offset "), std::string::npos);
}

TEST_F(McapAttachmentFaults, AttachmentIndexDiffers) {
  Bytes bad = file_;
  // Its log time (the third u64 of the first Attachment Index).
  bad[mcap_test::summary_record(bad, Opcode::kAttachmentIndex) + 16] ^= 0x01;
  mcap_test::refresh_summary_crc(bad);
  const auto problems = check(bad);
  EXPECT_TRUE(any_has(problems, "offset " + std::to_string(attachments_[0].offset) +
                                    ": attachment index differs from the attachment"))
      << all(problems);
}

TEST_F(McapAttachmentFaults, AttachmentIndexPointsNowhere) {
  Bytes bad = file_;
  bad[mcap_test::summary_record(bad, Opcode::kAttachmentIndex, 1)] ^= 0x01;  // its offset
  mcap_test::refresh_summary_crc(bad);
  const auto problems = check(bad);
  EXPECT_TRUE(any_has(problems, "attachment index points where no attachment starts"))
      << all(problems);
  EXPECT_TRUE(any_has(problems, "offset " + std::to_string(attachments_[1].offset) +
                                    ": attachment has no attachment index"))
      << all(problems);
}

TEST_F(McapAttachmentFaults, MetadataIndex) {
  Bytes bad = file_;
  bad[mcap_test::summary_record(bad, Opcode::kMetadataIndex) + 8] ^= 0x01;  // its length
  mcap_test::refresh_summary_crc(bad);
  const auto problems = check(bad);
  EXPECT_TRUE(any_has(problems, "offset " + std::to_string(metadata_[0].offset) +
                                    ": metadata index differs from the metadata record"))
      << all(problems);
}

TEST_F(McapAttachmentFaults, StatisticsCounts) {
  Bytes bad = file_;
  // attachment_count: after message_count (u64), schema_count (u16), channel_count (u32).
  bad[mcap_test::summary_record(bad, Opcode::kStatistics) + 14] = 7;
  mcap_test::refresh_summary_crc(bad);
  const auto problems = check(bad);
  EXPECT_TRUE(any_has(problems, "Statistics (7 attachments, 1 metadata) differ")) << all(problems);
}

}  // namespace
}  // namespace mcap
}  // namespace pasillo
