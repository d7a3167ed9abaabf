// libFuzzer target: the JSON of `pasillo topic pub`: the first byte picks one of the
// topic types, the rest is the JSON text. As run_topic_pub does, the text is parsed
// (parse_json_text) and read into the message (from_json); JsonFieldError, one line,
// is the one failure of either (any other exception would end `pasillo` with an
// uncaught exception: the first finding, a number like 1e400). A message that reads writes back to
// JSON that reads to the same message (to_json with non-finite values as strings).
#include <stddef.h>
#include <stdint.h>

#include <string>

#include "components/cli/live/topic_json.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace cli = pasillo::cli;

namespace {

template <class Message>
void read(const nlohmann::json& json) {
  Message msg;
  try {
    cli::from_json(json, &msg);
  } catch (const cli::JsonFieldError& e) {
    PASILLO_FUZZ_CHECK(std::string(e.what()).find('\n') == std::string::npos);
    return;
  }
  const nlohmann::ordered_json written = cli::to_json(msg, cli::NonFinite::kString);
  Message back;
  cli::from_json(nlohmann::json::parse(written.dump()), &back);
  PASILLO_FUZZ_CHECK(cli::to_json(back, cli::NonFinite::kString) == written);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  nlohmann::json json;
  try {
    json = cli::parse_json_text(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  } catch (const cli::JsonFieldError& e) {
    PASILLO_FUZZ_CHECK(std::string(e.what()).find('\n') == std::string::npos);
    return 0;
  }
  switch (data[0] % 10) {
    case 0: read<sensor_msgs::msg::LaserScan>(json); break;
    case 1: read<pasillo::msg::YawCommand>(json); break;
    case 2: read<pasillo::msg::NavTelemetry>(json); break;
    case 3: read<pasillo::msg::NavigatorSelect>(json); break;
    case 4: read<pasillo::msg::LaserCommand>(json); break;
    case 5: read<pasillo::msg::LaserState>(json); break;
    case 6: read<pasillo::msg::FirmwareTelemetry>(json); break;
    case 7: read<pasillo::msg::LinkStatus>(json); break;
    case 8: read<pasillo::msg::SimState>(json); break;
    default: read<pasillo::msg::SimWorld>(json); break;
  }
  return 0;
}
