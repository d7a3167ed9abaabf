// The ROS 2 .msg texts of our types, generated from idl/ at build time
// (scripts/idl_to_msg.py; the source is idl/CMakeLists.txt's generated
// msg_definitions.cpp): what a recording's schema holds (rosbag2's layout).
#ifndef PASILLO_COMPONENTS_COMMON_DDS_MSG_DEFINITIONS_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_MSG_DEFINITIONS_HPP

#include <string>
#include <vector>

namespace pasillo {
namespace dds {

/// One type's .msg texts.
struct MsgDefinition {
  const char* ros_type;  ///< "sensor_msgs/msg/LaserScan"
  const char* text;      ///< its own .msg text (constants, then fields, # comments)
  const char* full;      ///< text, then each dependency after 80 '=' and "MSG: pkg/Type"
};

/// Every type of idl/, in the order of idl/CMakeLists.txt's list.
const std::vector<MsgDefinition>& msg_definitions();

/// The definition of ros_type ("sensor_msgs/msg/LaserScan"), nullptr when idl/ has none.
inline const MsgDefinition* find_msg_definition(const std::string& ros_type) {
  for (const MsgDefinition& d : msg_definitions()) {
    if (ros_type == d.ros_type) return &d;
  }
  return nullptr;
}

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_MSG_DEFINITIONS_HPP
