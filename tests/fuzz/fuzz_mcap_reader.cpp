// libFuzzer target: any bytes as an MCAP file for McapReader, as `pasillo bag
// info/check` and the recorder's recovery will read it: open, the summary, the
// messages by index and by linear scan in both orders, check(). It refuses or
// reads them; every problem is one line naming the file and an offset; the
// unreadable tail never exceeds the input. A crash or sanitizer report is a finding.
#include <stddef.h>
#include <stdint.h>

#include <string>

#include "components/common/mcap/reader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

void check_line(const std::string& line) {
  PASILLO_FUZZ_CHECK(line.rfind("input.mcap: ", 0) == 0);
  PASILLO_FUZZ_CHECK(line.find('\n') == std::string::npos);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pasillo::mcap;
  ReaderOptions options;
  options.max_chunk_size = 1u << 20;  // bounded memory per input
  McapReader reader;
  if (!reader.open_bytes(Bytes(data, data + size), "input.mcap", options)) {
    check_line(reader.error());
    return 0;
  }
  reader.schemas();
  reader.channels();
  const auto indexed = reader.messages(MessageOrder::kLogTime);
  const auto scanned = reader.scanned_messages(MessageOrder::kFile);
  for (const auto& m : scanned) PASILLO_FUZZ_CHECK(m.data.size() <= size);
  PASILLO_FUZZ_CHECK(reader.unreadable_bytes() <= size);
  for (const std::string& line : reader.check()) check_line(line);
  return 0;
}
