// The known topics: the profile of each is the one its writer uses in components/*/.
#include "components/cli/topic_table.hpp"

namespace pasillo {
namespace cli {
namespace {

constexpr TopicInfo kTopics[] = {
    {"rt/scan", TopicType::kLaserScan, "sensor_msgs/msg/LaserScan", "sensor_data"},
    {"rt/scan_filtered", TopicType::kLaserScan, "sensor_msgs/msg/LaserScan", "sensor_data"},
    {"rt/yaw_cmd", TopicType::kYawCommand, "pasillo/msg/YawCommand", "yaw_cmd"},
    {"rt/nav_telemetry", TopicType::kNavTelemetry, "pasillo/msg/NavTelemetry", "telemetry"},
    {"rt/nav_select", TopicType::kNavigatorSelect, "pasillo/msg/NavigatorSelect", "select"},
    {"rt/laser_cmd", TopicType::kLaserCommand, "pasillo/msg/LaserCommand", "command"},
    {"rt/laser_state", TopicType::kLaserState, "pasillo/msg/LaserState", "state"},
    {"rt/firmware_telemetry", TopicType::kFirmwareTelemetry, "pasillo/msg/FirmwareTelemetry",
     "telemetry"},
    {"rt/link_status", TopicType::kLinkStatus, "pasillo/msg/LinkStatus", "telemetry"},
};

}  // namespace

const TopicInfo* find_topic(const std::string& name) {
  for (const TopicInfo& topic : kTopics) {
    if (name == topic.name) return &topic;
  }
  return nullptr;
}

std::string known_topic_names() {
  std::string names;
  for (const TopicInfo& topic : kTopics) {
    if (!names.empty()) names += ", ";
    names += topic.name;
  }
  return names;
}

}  // namespace cli
}  // namespace pasillo
