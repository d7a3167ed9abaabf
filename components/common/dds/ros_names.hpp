// ROS 2's spelling of DDS names (the rmw_fastrtps conventions): topic "rt/scan"
// is "/scan", type "sensor_msgs::msg::dds_::LaserScan_" is "sensor_msgs/msg/LaserScan".
#ifndef PASILLO_COMPONENTS_COMMON_DDS_ROS_NAMES_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_ROS_NAMES_HPP

#include <string>

namespace pasillo {
namespace dds {

/// "rt/scan" -> "/scan"; a name without the "rt/" prefix is kept as it is.
std::string ros_topic_name(const std::string& dds_topic);
/// "/scan" -> "rt/scan"; "rt/scan" is kept; anything else is kept as it is.
std::string dds_topic_name(const std::string& topic);
/// "pkg::msg::dds_::Type_" -> "pkg/msg/Type"; empty when the name is not of that form.
std::string ros_type_name(const std::string& dds_type);
/// "pkg/msg/Type" -> "pkg::msg::dds_::Type_"; empty when the name is not of that form.
std::string dds_type_name(const std::string& ros_type);

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_ROS_NAMES_HPP
