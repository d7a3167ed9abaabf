// JSON <-> topic message conversion for `pasillo topic echo` and `pasillo topic pub`:
// field names as in the IDL, nested structs as objects, sequences as arrays, numbers as
// numbers; JSON has no NaN or infinity, so non-finite floats are written as null (or, on
// request, as the strings "nan", "inf", "-inf") and read back from either form.
#ifndef PASILLO_COMPONENTS_CLI_LIVE_TOPIC_JSON_HPP
#define PASILLO_COMPONENTS_CLI_LIVE_TOPIC_JSON_HPP

#include <nlohmann/json.hpp>

#include <stdexcept>

#include "components/common/one_line.hpp"
#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "pasillo/msg/FirmwareTelemetry.h"
#include "pasillo/msg/LaserCommand.h"
#include "pasillo/msg/LaserState.h"
#include "pasillo/msg/LinkStatus.h"
#include "pasillo/msg/NavTelemetry.h"
#include "pasillo/msg/NavigatorSelect.h"
#include "pasillo/msg/ParamEvent.h"
#include "pasillo/msg/ParamReply.h"
#include "pasillo/msg/ParamRequest.h"
#include "pasillo/msg/SimState.h"
#include "pasillo/msg/SimWorld.h"
#include "pasillo/msg/YawCommand.h"
#include "sensor_msgs/msg/LaserScan.h"
#include "tf2_msgs/msg/TFMessage.h"

namespace pasillo {
namespace cli {

/// How to_json writes a float that is NaN or infinite.
enum class NonFinite {
  kNull,    ///< null (default; what most JSON readers accept)
  kString,  ///< "nan", "inf" or "-inf" (round-trips exactly through from_json)
};

/// A JSON value that does not fit the message: names the field ("header.stamp.sec",
/// "ranges[3]") and what was wrong, in one line.
class JsonFieldError : public std::runtime_error {
 public:
  /// what, with control characters escaped (one_line): always one line.
  explicit JsonFieldError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

/// Parses the JSON text a user gives `pasillo topic pub`; throws JsonFieldError (one line)
/// for text that is not JSON and for a number beyond the range of a double (1e400).
nlohmann::json parse_json_text(const std::string& text);

/// sensor_msgs/msg/LaserScan as a JSON object, fields in IDL order.
nlohmann::ordered_json to_json(const sensor_msgs::msg::LaserScan& msg, NonFinite non_finite);
/// pasillo/msg/YawCommand as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::YawCommand& msg, NonFinite non_finite);
/// pasillo/msg/NavTelemetry as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::NavTelemetry& msg, NonFinite non_finite);
/// pasillo/msg/NavigatorSelect as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::NavigatorSelect& msg, NonFinite non_finite);
/// pasillo/msg/LaserCommand as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::LaserCommand& msg, NonFinite non_finite);
/// pasillo/msg/LaserState as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::LaserState& msg, NonFinite non_finite);
/// pasillo/msg/FirmwareTelemetry as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::FirmwareTelemetry& msg, NonFinite non_finite);
/// pasillo/msg/LinkStatus as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::LinkStatus& msg, NonFinite non_finite);
/// pasillo/msg/SimState as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::SimState& msg, NonFinite non_finite);
/// pasillo/msg/SimWorld as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::SimWorld& msg, NonFinite non_finite);
/// diagnostic_msgs/msg/DiagnosticArray as a JSON object.
nlohmann::ordered_json to_json(const diagnostic_msgs::msg::DiagnosticArray& msg,
                               NonFinite non_finite);
/// tf2_msgs/msg/TFMessage as a JSON object.
nlohmann::ordered_json to_json(const tf2_msgs::msg::TFMessage& msg, NonFinite non_finite);
/// pasillo/msg/ParamRequest as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::ParamRequest& msg, NonFinite non_finite);
/// pasillo/msg/ParamReply as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::ParamReply& msg, NonFinite non_finite);
/// pasillo/msg/ParamEvent as a JSON object.
nlohmann::ordered_json to_json(const pasillo::msg::ParamEvent& msg, NonFinite non_finite);

/// Sets the fields of msg present in json (others keep their values); throws
/// JsonFieldError on an unknown field, a wrong type or an out-of-range number.
void from_json(const nlohmann::json& json, sensor_msgs::msg::LaserScan* msg);
/// As above, for pasillo/msg/YawCommand.
void from_json(const nlohmann::json& json, pasillo::msg::YawCommand* msg);
/// As above, for pasillo/msg/NavTelemetry.
void from_json(const nlohmann::json& json, pasillo::msg::NavTelemetry* msg);
/// As above, for pasillo/msg/NavigatorSelect.
void from_json(const nlohmann::json& json, pasillo::msg::NavigatorSelect* msg);
/// As above, for pasillo/msg/LaserCommand.
void from_json(const nlohmann::json& json, pasillo::msg::LaserCommand* msg);
/// As above, for pasillo/msg/LaserState.
void from_json(const nlohmann::json& json, pasillo::msg::LaserState* msg);
/// As above, for pasillo/msg/FirmwareTelemetry.
void from_json(const nlohmann::json& json, pasillo::msg::FirmwareTelemetry* msg);
/// As above, for pasillo/msg/LinkStatus.
void from_json(const nlohmann::json& json, pasillo::msg::LinkStatus* msg);
/// As above, for pasillo/msg/SimState.
void from_json(const nlohmann::json& json, pasillo::msg::SimState* msg);
/// As above, for pasillo/msg/SimWorld.
void from_json(const nlohmann::json& json, pasillo::msg::SimWorld* msg);
/// As above, for diagnostic_msgs/msg/DiagnosticArray.
void from_json(const nlohmann::json& json, diagnostic_msgs::msg::DiagnosticArray* msg);
/// As above, for tf2_msgs/msg/TFMessage.
void from_json(const nlohmann::json& json, tf2_msgs::msg::TFMessage* msg);
/// As above, for pasillo/msg/ParamRequest.
void from_json(const nlohmann::json& json, pasillo::msg::ParamRequest* msg);
/// As above, for pasillo/msg/ParamReply.
void from_json(const nlohmann::json& json, pasillo::msg::ParamReply* msg);
/// As above, for pasillo/msg/ParamEvent.
void from_json(const nlohmann::json& json, pasillo::msg::ParamEvent* msg);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_LIVE_TOPIC_JSON_HPP
