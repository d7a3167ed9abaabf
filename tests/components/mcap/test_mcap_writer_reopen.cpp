// One McapWriter, several files: open() after close() starts an empty file
// (schemas, channels, statistics, chunk / attachment / metadata indexes and the
// open chunk of the previous file do not carry over), so every file passes check().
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
using mcap_test::write_sample;

// The sample (3 schemas, 3 channels, several chunks) with an attachment and a metadata record.
void write_first(McapWriter& writer, const std::string& path) {
  ASSERT_EQ(write_sample(writer, path, Compression::kZstd, 4096, 300, false).size(), 300u)
      << writer.error();
  ASSERT_TRUE(writer.add_attachment("config/a.yaml", "application/yaml", 1, 2, Bytes{'a', '\n'}));
  ASSERT_TRUE(writer.add_metadata("recorder", {{"k", "v"}}));
  ASSERT_TRUE(writer.close()) << writer.error();
}

void expect_sound(const std::string& path) {
  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();
  const std::vector<std::string> problems = reader.check();
  EXPECT_TRUE(problems.empty()) << path << ": " << (problems.empty() ? "" : problems.front());
}

TEST(McapWriter, SecondFileAfterCloseStartsEmpty) {
  const std::string first = scratch_path("first.mcap");
  const std::string second = scratch_path("second.mcap");
  McapWriter writer;
  write_first(writer, first);
  expect_sound(first);

  // The second file: one schema, one channel, 5 messages in one chunk.
  WriterOptions options;
  options.compression = Compression::kLz4;
  options.overwrite = true;
  ASSERT_TRUE(writer.open(second, options)) << writer.error();
  EXPECT_EQ(writer.statistics().message_count, 0u);
  const uint16_t schema = writer.add_schema("pasillo/msg/YawCommand", "ros2msg", "float32 yaw\n");
  EXPECT_EQ(schema, 1u);  // ids start again
  const uint16_t channel = writer.add_channel(schema, "/yaw_cmd", "cdr");
  EXPECT_EQ(channel, 1u);
  const Bytes bytes{0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4};
  for (uint32_t i = 0; i < 5; ++i) {
    ASSERT_TRUE(writer.write(channel, i, 1000 + i, 1000 + i, bytes.data(), bytes.size()));
  }
  ASSERT_TRUE(writer.close()) << writer.error();
  expect_sound(second);

  McapReader reader;
  ASSERT_TRUE(reader.open(second)) << reader.error();
  EXPECT_EQ(reader.schemas().size(), 1u);
  EXPECT_EQ(reader.channels().size(), 1u);
  EXPECT_EQ(reader.chunk_indexes().size(), 1u);
  EXPECT_TRUE(reader.attachment_indexes().empty());
  EXPECT_TRUE(reader.metadata_indexes().empty());
  ASSERT_NE(reader.statistics(), nullptr);
  EXPECT_EQ(reader.statistics()->message_count, 5u);
  EXPECT_EQ(reader.statistics()->message_start_time, 1000u);
  EXPECT_EQ(reader.messages().size(), 5u);
  std::remove(first.c_str());
  std::remove(second.c_str());
}

// open() while a file is open is refused and leaves that file (and its open chunk) alone.
TEST(McapWriter, OpenWhileOpenIsRefusedAndKeepsTheFile) {
  const std::string path = scratch_path("kept.mcap");
  McapWriter writer;
  ASSERT_EQ(write_sample(writer, path, Compression::kNone, 1 << 20, 20, false).size(), 20u);
  EXPECT_FALSE(writer.open(scratch_path("other.mcap")));
  ASSERT_TRUE(writer.close()) << writer.error();
  expect_sound(path);
  McapReader reader;
  ASSERT_TRUE(reader.open(path));
  EXPECT_EQ(reader.messages().size(), 20u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mcap
}  // namespace pasillo
