// The streaming reader: a file many times larger than a chunk read through the
// chunk indexes, by the linear scan and in log-time order with the reader's
// buffers bounded by the largest chunk (its own high-water mark and the
// process's peak RSS), the same messages every way (log-time order as
// messages(kLogTime) sorts them), and a callback that stops the reading.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdio>
#include <string>

#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/writer.hpp"
#include "tests/components/mcap/mcap_sample.hpp"
#include "tests/components/mcap/mcap_test_files.hpp"

namespace pasillo {
namespace mcap {
namespace {

long peak_rss_kib() {
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// ~48 MB of 4.4 kB scan-sized messages (1081 float ranges and a header), chunks of 1 MiB.
std::string write_large(Compression compression, uint32_t* count) {
  const std::string path = mcap_test::scratch_path("large.mcap");
  McapWriter writer;
  WriterOptions options;
  options.compression = compression;
  options.chunk_size = 1u << 20;
  options.overwrite = true;
  EXPECT_TRUE(writer.open(path, options)) << writer.error();
  const uint16_t schema =
      writer.add_schema("sensor_msgs/msg/LaserScan", "ros2msg", mcap_test::laser_scan_definition());
  const uint16_t channel = writer.add_channel(schema, "/scan", "cdr");
  Bytes data(4400);
  uint32_t x = 12345;
  *count = 11000;
  for (uint32_t i = 0; i < *count; ++i) {
    for (std::size_t k = 0; k < data.size(); k += 4) {
      x = x * 1664525u + 1013904223u;
      data[k] = static_cast<uint8_t>(x >> 24);  // one random byte in four: compressible
    }
    EXPECT_TRUE(
        writer.write(channel, i, 1000000000ull + i * 25000000ull, 0, data.data(), data.size()));
  }
  EXPECT_TRUE(writer.close()) << writer.error();
  return path;
}

class McapStreaming : public ::testing::TestWithParam<Compression> {};

TEST_P(McapStreaming, MemoryBoundedByTheLargestChunk) {
  uint32_t count = 0;
  const std::string path = write_large(GetParam(), &count);
  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();
  ASSERT_TRUE(reader.has_summary());
  ASSERT_GT(reader.file_size(), 40u << 20 >> (GetParam() == Compression::kNone ? 0 : 2));
  uint64_t largest_chunk = 0;
  for (const ChunkIndex& c : reader.chunk_indexes()) {
    largest_chunk = std::max(largest_chunk, c.uncompressed_size + c.compressed_size);
  }
  uint64_t indexed = 0;
  uint64_t bytes = 0;
  uint32_t next_sequence = 0;
  bool in_order = true;
  reader.for_each_message([&](const MessageRef& m) {
    in_order = in_order && m.message.sequence == next_sequence++;
    ++indexed;
    bytes += m.message.size;
    return m.channel != nullptr && m.schema != nullptr;
  });
  EXPECT_TRUE(in_order);
  EXPECT_EQ(indexed, count);
  EXPECT_EQ(bytes, uint64_t{count} * 4400);
  uint64_t scanned = 0;
  reader.for_each_scanned_message([&](const MessageRef&) { return ++scanned > 0; });
  EXPECT_EQ(scanned, count);
  EXPECT_TRUE(reader.check().empty());
  // The buffers: one chunk compressed and uncompressed, plus the summary and a CRC block.
  EXPECT_LE(reader.peak_buffer_bytes(), largest_chunk + (2u << 20)) << reader.peak_buffer_bytes();
  // The whole test process (writer, reader, gtest) peaks below the uncompressed
  // file's size: reading it whole into memory would not.
  const long peak_kib = peak_rss_kib();
  std::printf(
      "file %llu bytes, largest chunk %llu (compressed + not), reader buffers at most "
      "%llu bytes, process peak RSS %ld KiB\n",
      static_cast<unsigned long long>(reader.file_size()),
      static_cast<unsigned long long>(largest_chunk),
      static_cast<unsigned long long>(reader.peak_buffer_bytes()), peak_kib);
  EXPECT_LT(peak_kib, 24 * 1024);
  if (GetParam() == Compression::kNone) {
    EXPECT_LT(static_cast<uint64_t>(peak_kib) * 1024, reader.file_size() / 2);
  }
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapStreaming,
                         ::testing::Values(Compression::kNone, Compression::kZstd,
                                           Compression::kLz4),
                         [](const ::testing::TestParamInfo<Compression>& p) {
                           return std::string(
                               p.param == Compression::kNone ? "none" : compression_name(p.param));
                         });

// Log-time order by merging chunks: the same messages, in the same order, as
// messages(kLogTime) sorts them in memory; the sample's chunks overlap in time
// (channel 3 is logged 1.5 steps early), so the merge must hold two at once.
void expect_log_time_merge(McapReader& reader, std::size_t count) {
  const auto sorted = reader.messages(MessageOrder::kLogTime);
  ASSERT_EQ(sorted.size(), count);
  std::size_t i = 0;
  bool same = true;
  reader.for_each_message_by_log_time([&](const MessageRef& m) {
    same = same && i < sorted.size() && sorted[i].log_time == m.message.log_time &&
           sorted[i].channel_id == m.message.channel_id &&
           sorted[i].sequence == m.message.sequence &&
           sorted[i].data == Bytes(m.message.data, m.message.data + m.message.size) &&
           m.channel != nullptr;
    if (!same && i < sorted.size()) {
      ADD_FAILURE() << "message " << i << ": log time " << m.message.log_time << " channel "
                    << m.message.channel_id << ", want " << sorted[i].log_time << " channel "
                    << sorted[i].channel_id;
      return false;
    }
    ++i;
    return true;
  });
  EXPECT_EQ(i, count);
  EXPECT_TRUE(same);
}

TEST_P(McapStreaming, LogTimeOrderByMergingChunks) {
  const std::string path = mcap_test::scratch_path("merge.mcap");
  McapWriter writer;
  ASSERT_EQ(mcap_test::write_sample(writer, path, GetParam(), 1024, 600, false).size(), 600u);
  ASSERT_TRUE(writer.flush());
  McapReader open_file;  // no summary: the scan's chunks
  ASSERT_TRUE(open_file.open(path));
  ASSERT_FALSE(open_file.has_summary());
  expect_log_time_merge(open_file, 600);
  ASSERT_TRUE(writer.close());
  McapReader closed;
  ASSERT_TRUE(closed.open(path));
  ASSERT_TRUE(closed.has_summary());
  ASSERT_GT(closed.chunk_indexes().size(), 30u);
  expect_log_time_merge(closed, 600);
  int seen = 0;
  EXPECT_FALSE(closed.for_each_message_by_log_time([&](const MessageRef&) { return ++seen < 5; }));
  EXPECT_EQ(seen, 5);
  std::remove(path.c_str());
}

TEST_P(McapStreaming, LogTimeMergeHoldsOneChunkWhenTheyDoNotOverlap) {
  uint32_t count = 0;
  const std::string path = write_large(GetParam(), &count);
  McapReader reader;
  ASSERT_TRUE(reader.open(path));
  uint64_t largest_chunk = 0;
  for (const ChunkIndex& c : reader.chunk_indexes()) {
    largest_chunk = std::max(largest_chunk, c.uncompressed_size + c.compressed_size);
  }
  uint64_t n = 0;
  uint64_t last = 0;
  bool ordered = true;
  reader.for_each_message_by_log_time([&](const MessageRef& m) {
    ordered = ordered && m.message.log_time >= last;
    last = m.message.log_time;
    ++n;
    return true;
  });
  EXPECT_EQ(n, count);
  EXPECT_TRUE(ordered);
  EXPECT_LE(reader.peak_buffer_bytes(), largest_chunk + (2u << 20)) << reader.peak_buffer_bytes();
  std::remove(path.c_str());
}

TEST(McapStreamingStop, CallbackFalseStops) {
  const std::string path = mcap_test::scratch_path("stop.mcap");
  McapWriter writer;
  ASSERT_EQ(mcap_test::write_sample(writer, path, Compression::kLz4, 2048, 300).size(), 300u);
  McapReader reader;
  ASSERT_TRUE(reader.open(path));
  int seen = 0;
  EXPECT_FALSE(reader.for_each_message([&](const MessageRef&) { return ++seen < 7; }));
  EXPECT_EQ(seen, 7);
  seen = 0;
  EXPECT_FALSE(reader.for_each_scanned_message([&](const MessageRef&) { return ++seen < 9; }));
  EXPECT_EQ(seen, 9);
  EXPECT_TRUE(reader.check().empty());  // a stopped scan does not stand for the whole file
  EXPECT_EQ(reader.scanned_messages().size(), 300u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mcap
}  // namespace pasillo
