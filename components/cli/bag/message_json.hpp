// Recorded CDR bytes to JSON: the channel's schema name (the ROS type,
// "sensor_msgs/msg/LaserScan") finds the generated type in the topic table, the
// generated Fast DDS type support deserialises the bytes (encapsulation header
// included, as the recorder stores them), and to_json of `pasillo topic echo`
// writes the message (NaN and infinities as "nan", "inf", "-inf").
#ifndef PASILLO_COMPONENTS_CLI_BAG_MESSAGE_JSON_HPP
#define PASILLO_COMPONENTS_CLI_BAG_MESSAGE_JSON_HPP

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace pasillo {
namespace cli {

/// Decodes one message's CDR bytes into JSON; false when they do not decode.
using MessageDecoder =
    std::function<bool(const uint8_t* data, std::size_t size, nlohmann::ordered_json& out)>;

/// The decoder for a ROS type name; empty when pasillo has no topic of that type.
MessageDecoder decoder_for(const std::string& ros_type_name);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_BAG_MESSAGE_JSON_HPP
