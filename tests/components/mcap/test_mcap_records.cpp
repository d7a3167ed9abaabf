// Golden checks of the MCAP record layouts against the specification's byte
// layout (opcode, u64 length, little-endian fields, u32-prefixed strings and
// maps), computed by hand here, and the layout of a whole tiny file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/records.hpp"
#include "components/common/mcap/writer.hpp"

namespace pasillo {
namespace mcap {
namespace {

Bytes text(const std::string& s) {
  return Bytes(s.begin(), s.end());
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// Opcode then a u64 length, as the specification lays out every record.
Bytes prefix(uint8_t opcode, uint8_t length) {
  return {opcode, length, 0, 0, 0, 0, 0, 0, 0};
}

const Bytes kHeaderBytes =
    cat({prefix(0x01, 19), {4, 0, 0, 0}, text("ros2"), {7, 0, 0, 0}, text("pasillo")});
const Bytes kSchemaBytes = cat({prefix(0x03, 36),
                                {1, 0},
                                {7, 0, 0, 0},
                                text("a/msg/B"),
                                {7, 0, 0, 0},
                                text("ros2msg"),
                                {8, 0, 0, 0},
                                text("int32 x\n")});
const Bytes kChannelBytes = cat({prefix(0x04, 33),
                                 {2, 0},
                                 {1, 0},
                                 {4, 0, 0, 0},
                                 text("rt/x"),
                                 {3, 0, 0, 0},
                                 text("cdr"),
                                 {10, 0, 0, 0},
                                 {1, 0, 0, 0},
                                 text("k"),
                                 {1, 0, 0, 0},
                                 text("v")});
const Bytes kMessageBytes = cat({prefix(0x05, 24),
                                 {2, 0},
                                 {7, 0, 0, 0},
                                 {8, 7, 6, 5, 4, 3, 2, 1},
                                 {9, 0, 0, 0, 0, 0, 0, 0},
                                 {0xAA, 0xBB}});
const uint8_t kPayload[2] = {0xAA, 0xBB};

TEST(McapRecords, HeaderLayout) {
  Bytes out;
  append_record(out, Header{"ros2", "pasillo"});
  EXPECT_EQ(out, kHeaderBytes);
  Header back;
  ASSERT_TRUE(decode(out.data() + 9, out.size() - 9, back));
  EXPECT_EQ(back.profile, "ros2");
  EXPECT_EQ(back.library, "pasillo");
}

TEST(McapRecords, SchemaLayout) {
  Bytes out;
  append_record(out, Schema{1, "a/msg/B", "ros2msg", text("int32 x\n")});
  EXPECT_EQ(out, kSchemaBytes);
  Schema back;
  ASSERT_TRUE(decode(out.data() + 9, out.size() - 9, back));
  EXPECT_EQ(back.name, "a/msg/B");
  EXPECT_EQ(back.data, text("int32 x\n"));
}

TEST(McapRecords, ChannelLayout) {
  Bytes out;
  append_record(out, Channel{2, 1, "rt/x", "cdr", {{"k", "v"}}});
  EXPECT_EQ(out, kChannelBytes);
  Channel back;
  ASSERT_TRUE(decode(out.data() + 9, out.size() - 9, back));
  EXPECT_EQ(back.topic, "rt/x");
  EXPECT_EQ(back.metadata.at("k"), "v");
}

TEST(McapRecords, MessageLayout) {
  Bytes out;
  append_record(out, MessageView{2, 7, 0x0102030405060708ull, 9, kPayload, 2});
  EXPECT_EQ(out, kMessageBytes);
  MessageView back;
  ASSERT_TRUE(decode(out.data() + 9, out.size() - 9, back));
  EXPECT_EQ(back.log_time, 0x0102030405060708ull);
  ASSERT_EQ(back.size, 2u);
  EXPECT_EQ(back.data[1], 0xBB);
}

TEST(McapRecords, ShortContentIsRefused) {
  for (std::size_t n = 0; n + 9 < kChannelBytes.size(); ++n) {
    Channel c;
    EXPECT_FALSE(decode(kChannelBytes.data() + 9, n, c)) << n;
  }
}

// A whole tiny file, uncompressed: magic, Header, Schema, Channel, one Chunk
// holding the Message, its Message Index, Data End, summary, footer, magic.
TEST(McapRecords, TinyFileLayout) {
  const std::string path = ::testing::TempDir() + "mcap_tiny.mcap";
  McapWriter writer;
  WriterOptions options;
  options.compression = Compression::kNone;
  options.overwrite = true;
  ASSERT_TRUE(writer.open(path, options)) << writer.error();
  ASSERT_EQ(writer.add_schema("a/msg/B", "ros2msg", "int32 x\n"), 1);
  ASSERT_EQ(writer.add_channel(1, "rt/x", "cdr", {{"k", "v"}}), 1);
  ASSERT_EQ(writer.add_channel(1, "rt/x", "cdr", {{"k", "v"}}), 2);
  ASSERT_TRUE(writer.write(2, 7, 0x0102030405060708ull, 9, kPayload, 2));
  ASSERT_TRUE(writer.close()) << writer.error();
  std::ifstream in(path, std::ios::binary);
  const Bytes file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  Bytes channel1 = kChannelBytes;
  channel1[9] = 1;  // channel id 1, else the same
  const Bytes magic(kMagic, kMagic + 8);
  // Chunk: start and end time, uncompressed size 33, its CRC, compression "", records.
  const uint32_t crc = crc32(kMessageBytes.data(), kMessageBytes.size());
  const Bytes chunk =
      cat({prefix(0x06, 8 + 8 + 8 + 4 + 4 + 8 + 33),
           {8, 7, 6, 5, 4, 3, 2, 1},
           {8, 7, 6, 5, 4, 3, 2, 1},
           {33, 0, 0, 0, 0, 0, 0, 0},
           {static_cast<uint8_t>(crc & 0xFF), static_cast<uint8_t>(crc >> 8 & 0xFF),
            static_cast<uint8_t>(crc >> 16 & 0xFF), static_cast<uint8_t>(crc >> 24 & 0xFF)},
           {0, 0, 0, 0},
           {33, 0, 0, 0, 0, 0, 0, 0},
           kMessageBytes});
  // Message Index for channel 2: one (log time, offset 0) entry.
  const Bytes index = cat({prefix(0x07, 2 + 4 + 16),
                           {2, 0},
                           {16, 0, 0, 0},
                           {8, 7, 6, 5, 4, 3, 2, 1},
                           {0, 0, 0, 0, 0, 0, 0, 0}});
  const Bytes data =
      cat({magic, kHeaderBytes, kSchemaBytes, channel1, kChannelBytes, chunk, index});
  ASSERT_GT(file.size(), data.size() + 13 + 29 + 8);
  EXPECT_EQ(Bytes(file.begin(), file.begin() + static_cast<long>(data.size())), data);
  // Data End with the CRC of everything before it.
  const uint32_t data_crc = crc32(data.data(), data.size());
  const Bytes data_end = cat(
      {prefix(0x0F, 4),
       {static_cast<uint8_t>(data_crc & 0xFF), static_cast<uint8_t>(data_crc >> 8 & 0xFF),
        static_cast<uint8_t>(data_crc >> 16 & 0xFF), static_cast<uint8_t>(data_crc >> 24 & 0xFF)}});
  EXPECT_EQ(Bytes(file.begin() + static_cast<long>(data.size()),
                  file.begin() + static_cast<long>(data.size() + 13)),
            data_end);
  // Footer: summary start right after Data End, then the closing magic.
  const std::size_t footer = file.size() - 8 - 29;
  EXPECT_EQ(file[footer], 0x02);
  EXPECT_EQ(load_u64(file.data() + footer + 9), data.size() + 13);
  EXPECT_EQ(Bytes(file.end() - 8, file.end()), magic);

  McapReader reader;
  ASSERT_TRUE(reader.open(path)) << reader.error();
  EXPECT_TRUE(reader.has_summary());
  EXPECT_TRUE(reader.check().empty());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mcap
}  // namespace pasillo
