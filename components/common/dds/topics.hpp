// The one topic table (DESIGN.md section 2): every DDS topic of pasillo as a typed
// descriptor (name, generated type, QoS profile of deploy/profiles/qos.xml, who writes
// and who reads it). Nodes make their readers and writers from a descriptor
// (Node::make_writer<YawCmdTopic>()), `pasillo topic` finds topics by name in the same
// table (find_topic, with_topic), and a test holds qos.xml and docs/COMPONENTS.md to it.
#ifndef PASILLO_COMPONENTS_COMMON_DDS_TOPICS_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_TOPICS_HPP

#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/NavigatorSelectPubSubTypes.h"
#include "pasillo/msg/ParamEventPubSubTypes.h"
#include "pasillo/msg/ParamReplyPubSubTypes.h"
#include "pasillo/msg/ParamRequestPubSubTypes.h"
#include "pasillo/msg/SimStatePubSubTypes.h"
#include "pasillo/msg/SimWorldPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"

namespace pasillo {
namespace dds {

/// The generated types of a topic descriptor: PubSubType (Fast DDS type support) and Type.
template <class PubSub>
struct TopicOf {
  using PubSubType = PubSub;               ///< generated Fast DDS type support
  using Type = typename PubSubType::type;  ///< generated message type
};

/// rt/scan: raw scans, REP-117 ranges [m], best effort.
struct ScanTopic : TopicOf<sensor_msgs::msg::LaserScanPubSubType> {
  static constexpr const char* name = "rt/scan";                         ///< DDS topic name
  static constexpr const char* type_name = "sensor_msgs/msg/LaserScan";  ///< ROS type name
  static constexpr const char* qos = "sensor_data";         ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-laser";   ///< who writes it
  static constexpr const char* readers = "pasillo-filter";  ///< who reads it
};
/// rt/scan_filtered: median-filtered scans.
struct ScanFilteredTopic : TopicOf<sensor_msgs::msg::LaserScanPubSubType> {
  static constexpr const char* name = "rt/scan_filtered";                ///< DDS topic name
  static constexpr const char* type_name = "sensor_msgs/msg/LaserScan";  ///< ROS type name
  static constexpr const char* qos = "sensor_data";         ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-filter";  ///< who writes it
  static constexpr const char* readers = "pasillo-navigator, pasillo-viewer";  ///< who reads it
};
/// rt/yaw_cmd: the yaw set-point, EXCLUSIVE ownership, deadline.
struct YawCmdTopic : TopicOf<pasillo::msg::YawCommandPubSubType> {
  static constexpr const char* name = "rt/yaw_cmd";                   ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/YawCommand";  ///< ROS type name
  static constexpr const char* qos = "yaw_cmd";                ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-navigator";  ///< who writes it
  static constexpr const char* readers = "pasillo-gateway, pasillo-viewer";  ///< who reads it
};
/// rt/nav_telemetry: what a navigator (or the firmware's ND) decided and why.
struct NavTelemetryTopic : TopicOf<pasillo::msg::NavTelemetryPubSubType> {
  static constexpr const char* name = "rt/nav_telemetry";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/NavTelemetry";  ///< ROS type name
  static constexpr const char* qos = "telemetry";  ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-navigator, pasillo-gateway";  ///< writers
  static constexpr const char* readers = "pasillo-viewer, pasillo-sim";         ///< who reads it
};
/// rt/nav_select: which navigator owns rt/yaw_cmd, and its method; transient local.
struct NavSelectTopic : TopicOf<pasillo::msg::NavigatorSelectPubSubType> {
  static constexpr const char* name = "rt/nav_select";                     ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/NavigatorSelect";  ///< ROS type name
  static constexpr const char* qos = "select";  ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo nav select, pasillo-viewer";  ///< writers
  static constexpr const char* readers = "pasillo-navigator";                   ///< who reads it
};
/// rt/laser_cmd: laser init / start / stop.
struct LaserCmdTopic : TopicOf<pasillo::msg::LaserCommandPubSubType> {
  static constexpr const char* name = "rt/laser_cmd";                   ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/LaserCommand";  ///< ROS type name
  static constexpr const char* qos = "command";  ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo laser, pasillo-viewer";   ///< who writes it
  static constexpr const char* readers = "pasillo-laser, pasillo-gateway";  ///< who reads it
};
/// rt/laser_state: the laser driver's state, frame counters and failed opens; transient local.
struct LaserStateTopic : TopicOf<pasillo::msg::LaserStatePubSubType> {
  static constexpr const char* name = "rt/laser_state";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/LaserState";  ///< ROS type name
  static constexpr const char* qos = "state";               ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-laser";   ///< who writes it
  static constexpr const char* readers = "pasillo-viewer";  ///< who reads it
};
/// rt/firmware_telemetry: the firmware's mode, pulse and counters, through the gateway.
struct FirmwareTelemetryTopic : TopicOf<pasillo::msg::FirmwareTelemetryPubSubType> {
  static constexpr const char* name = "rt/firmware_telemetry";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/FirmwareTelemetry";  ///< ROS type name
  static constexpr const char* qos = "telemetry";            ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-gateway";  ///< who writes it
  static constexpr const char* readers = "pasillo-viewer";   ///< who reads it
};
/// rt/link_status: the gateway's link counters, round trip and deadline alarm.
struct LinkStatusTopic : TopicOf<pasillo::msg::LinkStatusPubSubType> {
  static constexpr const char* name = "rt/link_status";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/LinkStatus";  ///< ROS type name
  static constexpr const char* qos = "telemetry";            ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-gateway";  ///< who writes it
  static constexpr const char* readers = "pasillo-viewer";   ///< who reads it
};
/// rt/sim_state: the simulated vehicle once per simulation step.
struct SimStateTopic : TopicOf<pasillo::msg::SimStatePubSubType> {
  static constexpr const char* name = "rt/sim_state";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/SimState";  ///< ROS type name
  static constexpr const char* qos = "telemetry";           ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-sim";     ///< who writes it
  static constexpr const char* readers = "pasillo-viewer";  ///< who reads it
};
/// rt/sim_world: the simulated world (walls, obstacles, goal); transient local.
struct SimWorldTopic : TopicOf<pasillo::msg::SimWorldPubSubType> {
  static constexpr const char* name = "rt/sim_world";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/SimWorld";  ///< ROS type name
  static constexpr const char* qos = "state";               ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-sim";     ///< who writes it
  static constexpr const char* readers = "pasillo-viewer";  ///< who reads it
};
/// rt/param_request: list, describe, get or set one node's parameters (docs/PARAMS_LIVE.md).
struct ParamRequestTopic : TopicOf<pasillo::msg::ParamRequestPubSubType> {
  static constexpr const char* name = "rt/param_request";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/ParamRequest";  ///< ROS type name
  static constexpr const char* qos = "command";            ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo param";  ///< who writes it
  static constexpr const char* readers =
      "pasillo-laser, pasillo-filter, pasillo-navigator, pasillo-gateway";  ///< who reads it
};
/// rt/param_reply: a node's answer to a parameter request (accepted, or why not).
struct ParamReplyTopic : TopicOf<pasillo::msg::ParamReplyPubSubType> {
  static constexpr const char* name = "rt/param_reply";               ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/ParamReply";  ///< ROS type name
  static constexpr const char* qos = "command";  ///< data_writer/data_reader profile
  static constexpr const char* writers =
      "pasillo-laser, pasillo-filter, pasillo-navigator, pasillo-gateway";  ///< who writes it
  static constexpr const char* readers = "pasillo param";                   ///< who reads it
};
/// rt/param_events: every accepted parameter change once applied; transient local, last 10.
struct ParamEventsTopic : TopicOf<pasillo::msg::ParamEventPubSubType> {
  static constexpr const char* name = "rt/param_events";              ///< DDS topic name
  static constexpr const char* type_name = "pasillo/msg/ParamEvent";  ///< ROS type name
  static constexpr const char* qos = "events";  ///< data_writer/data_reader profile
  static constexpr const char* writers =
      "pasillo-laser, pasillo-filter, pasillo-navigator, pasillo-gateway";  ///< who writes it
  static constexpr const char* readers = "pasillo record";                  ///< who reads it
};

/// rt/diagnostics: every component's health (ROS 2 diagnostics), 1 Hz and on each level change.
struct DiagnosticsTopic : TopicOf<diagnostic_msgs::msg::DiagnosticArrayPubSubType> {
  static constexpr const char* name = "rt/diagnostics";  ///< DDS topic name
  static constexpr const char* type_name =
      "diagnostic_msgs/msg/DiagnosticArray";                 ///< ROS type name
  static constexpr const char* qos = "diagnostics";          ///< data_writer/data_reader profile
  static constexpr const char* writers = "every component";  ///< who writes it
  static constexpr const char* readers = "pasillo-viewer, pasillo doctor";  ///< who reads it
};

/// rt/tf_static: the laser's mount (base_link -> laser), once at start; transient local, as
/// ROS 2's static transform broadcaster (reliable, keep last 1), so rviz2 places the scans.
struct TfStaticTopic : TopicOf<tf2_msgs::msg::TFMessagePubSubType> {
  static constexpr const char* name = "rt/tf_static";                 ///< DDS topic name
  static constexpr const char* type_name = "tf2_msgs/msg/TFMessage";  ///< ROS type name
  static constexpr const char* qos = "state";              ///< data_writer/data_reader profile
  static constexpr const char* writers = "pasillo-laser";  ///< who writes it
  static constexpr const char* readers =
      "ROS 2 tools (rviz2, Foxglove), pasillo record";  ///< readers
};

/// A list of topic descriptors.
template <class... Topics>
struct TopicList {};

/// Every topic, in the order of the table in docs/COMPONENTS.md.
using AllTopics = TopicList<ScanTopic, ScanFilteredTopic, YawCmdTopic, NavTelemetryTopic,
                            NavSelectTopic, LaserCmdTopic, LaserStateTopic, FirmwareTelemetryTopic,
                            LinkStatusTopic, SimStateTopic, SimWorldTopic, DiagnosticsTopic,
                            TfStaticTopic, ParamRequestTopic, ParamReplyTopic, ParamEventsTopic>;

/// One row of the table, for look-ups by name at run time.
struct TopicInfo {
  const char* name;       ///< DDS topic name ("rt/scan")
  const char* type_name;  ///< ROS type name ("sensor_msgs/msg/LaserScan")
  const char* qos;        ///< data_writer / data_reader profile in qos.xml
  const char* writers;    ///< who writes it
  const char* readers;    ///< who reads it
  std::size_t index;      ///< position in AllTopics
};

namespace detail {

template <class... Topics, std::size_t... I>
constexpr std::array<TopicInfo, sizeof...(Topics)> make_table(TopicList<Topics...>,
                                                              std::index_sequence<I...>) {
  return {{TopicInfo{Topics::name, Topics::type_name, Topics::qos, Topics::writers, Topics::readers,
                     I}...}};
}
template <class... Topics>
constexpr std::array<TopicInfo, sizeof...(Topics)> make_table(TopicList<Topics...> list) {
  return make_table(list, std::index_sequence_for<Topics...>{});
}

template <class F, class Topic, class... Rest>
decltype(auto) with_topic_at(std::size_t index, F&& f, TopicList<Topic, Rest...>) {
  if constexpr (sizeof...(Rest) == 0) {
    return f(Topic{});
  } else {
    if (index == 0) return f(Topic{});
    return with_topic_at(index - 1, std::forward<F>(f), TopicList<Rest...>{});
  }
}

}  // namespace detail

/// The table: one row per descriptor of AllTopics, in that order.
inline constexpr auto kTopics = detail::make_table(AllTopics{});

/// The topic called name, nullptr when there is none.
const TopicInfo* find_topic(const std::string& name);
/// The topic names, comma separated, for error messages.
std::string known_topic_names();

/// Calls f(Descriptor{}) with the descriptor of topic; returns what f returns (f must
/// return the same type for every descriptor).
template <class F>
decltype(auto) with_topic(const TopicInfo& topic, F&& f) {
  return detail::with_topic_at(topic.index, std::forward<F>(f), AllTopics{});
}

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_TOPICS_HPP
