// dds::recorded_message (components/common/dds/recorded_message.hpp), the one
// decoding of a recorded message: topic names in every form, a channel's schema
// name, the topic table's type of a schema, and recorded CDR bytes (encapsulation
// header first) back to the generated message; bad bytes refused, never thrown.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <string>

#include "components/common/dds/recorded_message.hpp"

namespace pasillo {
namespace dds {
namespace {

mcap::Bytes cdr_of(pasillo::msg::YawCommand& message) {
  pasillo::msg::YawCommandPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  EXPECT_TRUE(type.serialize(&message, &payload));
  return mcap::Bytes(payload.data, payload.data + payload.length);
}

TEST(RecordedMessage, TopicNamesInEveryFormAreTheRosForm) {
  EXPECT_EQ(recorded_topic_name("rt/scan"), "/scan");
  EXPECT_EQ(recorded_topic_name("/scan"), "/scan");
  EXPECT_EQ(recorded_topic_name("scan"), "/scan");
  EXPECT_EQ(recorded_topic_name("rt/"), "/");
  EXPECT_EQ(recorded_topic_name(""), "/");
}

TEST(RecordedMessage, ChannelSchemaNameAndTheTopicTablesType) {
  std::map<uint16_t, mcap::Schema> schemas;
  schemas[1].name = "sensor_msgs/msg/LaserScan";
  mcap::Channel channel;
  channel.schema_id = 1;
  EXPECT_EQ(channel_schema_name(schemas, channel), "sensor_msgs/msg/LaserScan");
  channel.schema_id = 0;
  EXPECT_EQ(channel_schema_name(schemas, channel), "");
  channel.schema_id = 7;
  EXPECT_EQ(channel_schema_name(schemas, channel), "");

  const TopicInfo* scan = find_topic_of_type("sensor_msgs/msg/LaserScan");
  ASSERT_NE(scan, nullptr);
  EXPECT_STREQ(scan->name, "rt/scan");  // the first of the table's two LaserScan topics
  EXPECT_EQ(find_topic_of_type("std_msgs/msg/String"), nullptr);
}

TEST(RecordedMessage, RecordedBytesBackToTheMessage) {
  pasillo::msg::YawCommand sent;
  sent.yaw_rad(0.25f);
  sent.source("nd");
  sent.sequence_number(42);
  mcap::RecordedMessage recorded;
  recorded.data = cdr_of(sent);
  pasillo::msg::YawCommand got;
  ASSERT_TRUE(decode_recorded<pasillo::msg::YawCommandPubSubType>(recorded, &got));
  EXPECT_EQ(got.yaw_rad(), 0.25f);
  EXPECT_EQ(got.source(), "nd");
  EXPECT_EQ(got.sequence_number(), 42u);
}

TEST(RecordedMessage, BadBytesAreRefused) {
  pasillo::msg::YawCommand sent;
  sent.source("a source name long enough to be cut");
  const mcap::Bytes whole = cdr_of(sent);
  pasillo::msg::YawCommand got;
  for (std::size_t n = 0; n < 4; ++n) {  // not even the encapsulation header
    EXPECT_FALSE(decode_recorded<pasillo::msg::YawCommandPubSubType>(whole.data(), n, &got)) << n;
  }
  // A string whose length runs past the bytes (fastcdr throws: caught).
  EXPECT_FALSE(
      decode_recorded<pasillo::msg::YawCommandPubSubType>(whole.data(), whole.size() - 8, &got));
}

}  // namespace
}  // namespace dds
}  // namespace pasillo
