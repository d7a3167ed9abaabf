// A Fast DDS type support that keeps a sample as the serialised bytes received
// (the 4-byte encapsulation header included, as rosbag2 stores them) and
// writes bytes as given: what the recorder and the player use, so that no
// sample is ever deserialised and serialised again. Registered under any
// type name (the writer's, e.g. "sensor_msgs::msg::dds_::LaserScan_").
#ifndef PASILLO_COMPONENTS_COMMON_DDS_RAW_CDR_TYPE_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_RAW_CDR_TYPE_HPP

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pasillo {
namespace dds {

/// One sample: the serialised payload, encapsulation header first.
struct RawCdrSample {
  std::vector<uint8_t> bytes;
};

/// Type support of keyless topics whose samples are RawCdrSample.
class RawCdrType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// A type support registered as `dds_type_name`.
  explicit RawCdrType(const std::string& dds_type_name);

  /// Copies the sample's bytes into the payload; false when they do not fit or
  /// are shorter than the encapsulation header.
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  /// Copies the payload's bytes (encapsulation header included) into the sample.
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  /// The sample's byte count.
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  /// Keyless: no instance handle.
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override;
};

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_RAW_CDR_TYPE_HPP
