// A writer's offered QoS as rosbag2 writes it in a channel's metadata
// ("offered_qos_profiles": a YAML list, rmw's enum numbers, durations as sec/nsec)
// and read back by `pasillo play` for topics the table does not know.
#ifndef PASILLO_COMPONENTS_CLI_RECORD_QOS_YAML_HPP
#define PASILLO_COMPONENTS_CLI_RECORD_QOS_YAML_HPP

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/WriterQos.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace pasillo {
namespace cli {

/// rmw's numbers (rmw/types.h): what rosbag2 writes.
enum RmwHistory { kHistoryKeepLast = 1, kHistoryKeepAll = 2, kHistoryUnknown = 3 };
enum RmwReliability { kReliable = 1, kBestEffort = 2 };
enum RmwDurability { kTransientLocal = 1, kVolatile = 2 };
enum RmwLiveliness {
  kLivelinessAutomatic = 1,
  kLivelinessManualByNode = 2,
  kLivelinessByTopic = 3
};

/// A duration as rmw writes it; infinite is RMW_DURATION_INFINITE (INT64_MAX ns:
/// {9223372036, 854775807}, what rosbag2 since Humble writes); {2147483647, 4294967295}
/// (Fast DDS's infinite, older bags) is read as infinite too.
struct RmwDuration {
  int64_t sec = 9223372036;
  uint64_t nsec = 854775807u;
};

/// One writer's offered QoS in rmw's terms.
struct OfferedQos {
  int history = kHistoryUnknown;  ///< discovery does not carry a writer's history
  int depth = 0;
  int reliability = kReliable;
  int durability = kVolatile;
  RmwDuration deadline;
  RmwDuration lifespan;
  int liveliness = kLivelinessAutomatic;
  RmwDuration liveliness_lease_duration;
};

/// What a discovered writer offers (its discovery data).
OfferedQos offered_qos(const eprosima::fastdds::dds::WriterQos& qos);
/// The "offered_qos_profiles" YAML of these writers (rosbag2's layout).
std::string offered_qos_yaml(const std::vector<OfferedQos>& writers);
/// The profiles of an "offered_qos_profiles" YAML; empty when it cannot be read.
std::vector<OfferedQos> parse_offered_qos_yaml(const std::string& yaml);
/// A writer QoS offering `offered` (keep last `depth` when its history is unknown;
/// automatic liveliness).
eprosima::fastdds::dds::DataWriterQos writer_qos(const OfferedQos& offered, int depth);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_RECORD_QOS_YAML_HPP
