// `pasillo topic echo/pub` support of the gateway's topic types: rt/firmware_telemetry
// and rt/link_status are in the topic table (name, type, QoS profile) and every field of
// both round-trips through JSON (components/cli/live/topic_json.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "components/cli/live/topic_json.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace {

const char* kTelemetry =
    R"({"stamp":{"sec":1700000000,"nanosec":5},"mode":1,"laser_state":2,"flags":3,)"
    R"("failsafe":true,"pulse_us":1616,"setpoint_age_ms":65535,"watchdog_trips":7,)"
    R"("frames_good":123456,"frames_bad":9,"uptime_ms":4000000000,"link_sequence":65535,)"
    R"("received":44,"sequence_gaps":2})";

const char* kStatus =
    R"({"stamp":{"sec":3,"nanosec":4},"transport":"xbee","device":"/dev/ttyUSB0",)"
    R"("connected":true,"reconnects":1,"frames_sent":100,"frames_good":90,"frames_bad":21,)"
    R"("frames_rejected_checksum":1,"frames_rejected_length":2,)"
    R"("frames_rejected_interrupted":3,"frames_rejected_timeout":4,)"
    R"("frames_rejected_bad_escape":5,"frames_rejected_garbage":6,"frames_ignored":7,)"
    R"("messages_good":80,"messages_bad":21,"messages_rejected_too_short":1,)"
    R"("messages_rejected_version":2,"messages_rejected_crc":3,"messages_rejected_type":4,)"
    R"("messages_rejected_length":5,"messages_rejected_value":6,)"
    R"("messages_rejected_unsigned":7,"messages_rejected_unknown_link":8,)"
    R"("messages_rejected_bad_tag":9,"messages_rejected_replay":10,"setpoints_sent":60,)"
    R"("neutral_sent":10,"heartbeats_sent":30,"laser_commands_sent":2,)"
    R"("commands_received":50,"commands_rejected":3,"commands_stale":4,"laser_commands_rejected":1,)"
    R"("retries":12,"tx_failures":1,"tx_status_timeouts":2,"tx_delivered":88,)"
    R"("rtt_last_ms":12.5,"rtt_mean_ms":"nan","rtt_samples":0,)"
    R"("yaw_owner_source":"nav-a","yaw_owner_strength":-1,"deadline_alarm":true,)"
    R"("deadline_alarms":4,"deadline_missed_dds":5,"last_command_age_ms":"inf"})";

template <class Msg>
std::string round_trip(const char* text) {
  Msg msg;
  cli::from_json(nlohmann::json::parse(text), &msg);
  return cli::to_json(msg, cli::NonFinite::kString).dump();
}

TEST(GatewayTopics, AreRegisteredWithTheirTypesAndProfiles) {
  const dds::TopicInfo* t = dds::find_topic("rt/firmware_telemetry");
  ASSERT_NE(t, nullptr);
  EXPECT_STREQ(t->type_name, "pasillo/msg/FirmwareTelemetry");
  EXPECT_STREQ(t->qos, "telemetry");
  const dds::TopicInfo* s = dds::find_topic("rt/link_status");
  ASSERT_NE(s, nullptr);
  EXPECT_STREQ(s->type_name, "pasillo/msg/LinkStatus");
  EXPECT_STREQ(s->qos, "telemetry");
  EXPECT_NE(dds::known_topic_names().find("rt/link_status"), std::string::npos);
  // The dispatch reaches the generated type.
  const int size = dds::with_topic(*s, [](auto descriptor) {
    using PubSub = typename decltype(descriptor)::PubSubType;
    return PubSub().getName() == std::string("pasillo::msg::dds_::LinkStatus_") ? 1 : 0;
  });
  EXPECT_EQ(size, 1);
}

TEST(GatewayTopics, EveryFieldRoundTripsThroughJson) {
  EXPECT_EQ(round_trip<pasillo::msg::FirmwareTelemetry>(kTelemetry),
            nlohmann::ordered_json::parse(kTelemetry).dump());
  EXPECT_EQ(round_trip<pasillo::msg::LinkStatus>(kStatus),
            nlohmann::ordered_json::parse(kStatus).dump());
}

TEST(GatewayTopics, BadFieldsAreNamed) {
  pasillo::msg::LinkStatus msg;
  try {
    cli::from_json(nlohmann::json::parse(R"({"retries":-1})"), &msg);
    FAIL() << "accepted a negative count";
  } catch (const cli::JsonFieldError& e) {
    EXPECT_NE(std::string(e.what()).find("retries"), std::string::npos) << e.what();
  }
  pasillo::msg::FirmwareTelemetry t;
  EXPECT_THROW(cli::from_json(nlohmann::json::parse(R"({"pulse":1})"), &t), cli::JsonFieldError);
}

}  // namespace
}  // namespace pasillo
