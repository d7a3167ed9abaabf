// The topics the live `pasillo` commands know (DESIGN.md section 2): name, message type
// and the QoS profile of deploy/profiles/qos.xml their components use, plus a dispatch
// from a topic to its generated PubSubType.
#ifndef PASILLO_COMPONENTS_CLI_TOPIC_TABLE_HPP
#define PASILLO_COMPONENTS_CLI_TOPIC_TABLE_HPP

#include <string>

#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"

namespace pasillo {
namespace cli {

/// The message type of a known topic.
enum class TopicType {
  kLaserScan,          ///< sensor_msgs/msg/LaserScan
  kYawCommand,         ///< pasillo/msg/YawCommand
  kNavTelemetry,       ///< pasillo/msg/NavTelemetry
  kNavigatorSelect,    ///< pasillo/msg/NavigatorSelect
  kLaserCommand,       ///< pasillo/msg/LaserCommand
  kLaserState,         ///< pasillo/msg/LaserState
  kFirmwareTelemetry,  ///< pasillo/msg/FirmwareTelemetry
  kLinkStatus,         ///< pasillo/msg/LinkStatus
};

/// One known topic.
struct TopicInfo {
  const char* name;         ///< DDS topic name ("rt/scan")
  TopicType type;           ///< message type
  const char* type_label;   ///< ROS-style type name ("sensor_msgs/msg/LaserScan")
  const char* qos_profile;  ///< data_writer / data_reader profile in qos.xml
};

/// The known topic called name, nullptr when there is none.
const TopicInfo* find_topic(const std::string& name);
/// The known topic names, comma separated, for error messages.
std::string known_topic_names();

/// Names a generated PubSubType for a generic lambda.
template <class PubSubType>
struct TypeTag {
  using Type = PubSubType;  ///< the generated PubSubType
};

/// Calls f(TypeTag<PubSubType>{}) with the PubSubType of type; returns what f returns.
template <class F>
int with_topic_type(TopicType type, F&& f) {
  switch (type) {
    case TopicType::kLaserScan: return f(TypeTag<sensor_msgs::msg::LaserScanPubSubType>{});
    case TopicType::kYawCommand: return f(TypeTag<pasillo::msg::YawCommandPubSubType>{});
    case TopicType::kNavTelemetry: return f(TypeTag<pasillo::msg::NavTelemetryPubSubType>{});
    case TopicType::kNavigatorSelect: return f(TypeTag<pasillo::msg::NavigatorSelectPubSubType>{});
    case TopicType::kLaserCommand: return f(TypeTag<pasillo::msg::LaserCommandPubSubType>{});
    case TopicType::kLaserState: return f(TypeTag<pasillo::msg::LaserStatePubSubType>{});
    case TopicType::kFirmwareTelemetry:
      return f(TypeTag<pasillo::msg::FirmwareTelemetryPubSubType>{});
    case TopicType::kLinkStatus: return f(TypeTag<pasillo::msg::LinkStatusPubSubType>{});
  }
  return f(TypeTag<pasillo::msg::LaserStatePubSubType>{});
}

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_TOPIC_TABLE_HPP
