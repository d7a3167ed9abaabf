// libFuzzer target: any bytes as a recorded message for `pasillo bag export`:
// the first byte picks a row of the topic table (its ROS type), the rest is
// handed to that type's decoder (generated Fast DDS type support on the CDR
// bytes, then to_json) and, when it decodes, written as a JSON line and
// flattened into CSV cells. It decodes or refuses; a crash, an exception out
// of the decoder or a sanitizer report is a finding.
#include <stddef.h>
#include <stdint.h>

#include <string>
#include <utility>
#include <vector>

#include "components/cli/bag/csv_row.hpp"
#include "components/cli/bag/message_json.hpp"
#include "components/common/dds/topics.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const auto& topic = pasillo::dds::kTopics[data[0] % pasillo::dds::kTopics.size()];
  const pasillo::cli::MessageDecoder decoder = pasillo::cli::decoder_for(topic.type_name);
  PASILLO_FUZZ_CHECK(static_cast<bool>(decoder));
  nlohmann::ordered_json message;
  if (!decoder(data + 1, size - 1, message)) return 0;
  const std::string line =
      message.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  PASILLO_FUZZ_CHECK(line.find('\n') == std::string::npos);
  std::vector<std::pair<std::string, std::string>> cells;
  pasillo::cli::flatten_json(message, "", cells);
  for (const auto& cell : cells) pasillo::cli::csv_field(cell.second);
  return 0;
}
