// LogTimeCursor: the messages McapReader::messages(kLogTime) gives (of the wanted
// channels, in that order), pulled one at a time through a bounded queue; rewind()
// gives them again from the first; a cursor dropped mid-file stops its thread; a
// file without chunks (messages outside chunks) still gives its messages by log time.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "components/common/mcap/log_time_cursor.hpp"
#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/writer.hpp"
#include "tests/components/mcap/mcap_sample.hpp"
#include "tests/components/mcap/mcap_test_files.hpp"

namespace pasillo {
namespace mcap {
namespace {

// The wanted messages in log-time order, as the whole-file reader gives them.
std::vector<RecordedMessage> expected(const std::string& path, uint16_t unwanted) {
  McapReader reader;
  EXPECT_TRUE(reader.open(path)) << reader.error();
  std::vector<RecordedMessage> out;
  for (RecordedMessage& m : reader.messages(MessageOrder::kLogTime)) {
    if (m.channel_id != unwanted) out.push_back(std::move(m));
  }
  return out;
}

// Pulls `count` messages (all when 0) and holds them to want[from...].
std::size_t expect_pulled(LogTimeCursor& cursor, const std::vector<RecordedMessage>& want,
                          std::size_t count = 0) {
  std::size_t i = 0;
  for (const RecordedMessage* m = cursor.peek(); m != nullptr; m = cursor.peek()) {
    if (count != 0 && i == count) break;
    EXPECT_LT(i, want.size());
    if (i >= want.size()) break;
    EXPECT_EQ(m->channel_id, want[i].channel_id) << i;
    EXPECT_EQ(m->log_time, want[i].log_time) << i;
    EXPECT_EQ(m->sequence, want[i].sequence) << i;
    EXPECT_EQ(m->data, want[i].data) << i;
    cursor.pop();
    ++i;
  }
  return i;
}

TEST(LogTimeCursor, GivesTheLogTimeOrderOfTheWantedChannels) {
  const std::string path = mcap_test::scratch_path("cursor.mcap");
  McapWriter writer;
  // 4 KiB chunks; channel 3's log times run 1.5 steps early, so chunks overlap in time.
  ASSERT_EQ(mcap_test::write_sample(writer, path, Compression::kZstd, 4096, 900).size(), 900u);
  const std::vector<RecordedMessage> want = expected(path, 2);
  ASSERT_EQ(want.size(), 600u);

  LogTimeCursor cursor(
      path, [](uint16_t channel) { return channel != 2; }, 8);
  EXPECT_EQ(expect_pulled(cursor, want, 250), 250u);  // part way, then again from the first
  cursor.rewind();
  EXPECT_EQ(expect_pulled(cursor, want), want.size());
  EXPECT_EQ(cursor.peek(), nullptr);  // the end stays the end
  EXPECT_LE(cursor.peak_queued(), 8u);
  std::remove(path.c_str());
}

TEST(LogTimeCursor, DroppedMidFileAndMissingFile) {
  const std::string path = mcap_test::scratch_path("dropped.mcap");
  McapWriter writer;
  ASSERT_EQ(mcap_test::write_sample(writer, path, Compression::kLz4, 4096, 300).size(), 300u);
  {
    LogTimeCursor cursor(
        path, [](uint16_t) { return true; }, 4);
    ASSERT_NE(cursor.peek(), nullptr);  // its thread now waits on a full queue
  }                                     // and is stopped here
  LogTimeCursor missing(mcap_test::scratch_path("none.mcap"), [](uint16_t) { return true; });
  EXPECT_EQ(missing.peek(), nullptr);
  std::remove(path.c_str());
}

// Magic, Header, a schema and a channel, then messages outside any chunk, log times
// out of file order, and no summary (as rosbag2's unchunked preset, or a cut file).
TEST(LogTimeCursor, FileWithoutChunksStillByLogTime) {
  Bytes file(kMagic, kMagic + sizeof(kMagic));
  append_record(file, Header{"ros2", "test"});
  Schema schema;
  schema.id = 1;
  schema.name = "pasillo/msg/YawCommand";
  schema.encoding = "ros2msg";
  append_record(file, schema);
  Channel channel;
  channel.id = 1;
  channel.schema_id = 1;
  channel.topic = "/yaw_cmd";
  channel.message_encoding = "cdr";
  append_record(file, channel);
  const uint8_t bytes[6] = {0x00, 0x01, 0x00, 0x00, 7, 7};
  for (uint64_t t : {30u, 10u, 20u}) {
    append_record(file, MessageView{1, static_cast<uint32_t>(t), t, t, bytes, sizeof bytes});
  }
  const std::string path = mcap_test::scratch_path("unchunked.mcap");
  mcap_test::write_whole(path, file);

  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();
  std::vector<uint64_t> times;
  for_each_message_in_log_time(reader, [&](const MessageRef& ref) {
    EXPECT_NE(ref.channel, nullptr);
    EXPECT_NE(ref.schema, nullptr);
    times.push_back(ref.message.log_time);
    return true;
  });
  EXPECT_EQ(times, (std::vector<uint64_t>{10, 20, 30}));
  LogTimeCursor cursor(path, [](uint16_t) { return true; });
  for (uint64_t t : {10u, 20u, 30u}) {
    const RecordedMessage* m = cursor.peek();
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->log_time, t);
    cursor.pop();
  }
  EXPECT_EQ(cursor.peek(), nullptr);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mcap
}  // namespace pasillo
