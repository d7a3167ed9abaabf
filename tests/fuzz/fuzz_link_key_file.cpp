// libFuzzer target: any bytes as a link signing key file (chmod 600), read by
// load_link_key as pasillo-gateway --link-key and pasillo-firmware-host do. It gives
// the 32 bytes the 64 hex digits spell (whitespace around them allowed) or false
// with one line naming the file; a crash or sanitizer report is a finding.
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>

#include <cctype>
#include <string>

#include "components/common/link_key_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = pasillo::fuzz::write_input(data, size, "link.key");
  PASILLO_FUZZ_CHECK(::chmod(path.c_str(), 0600) == 0);
  uint8_t key[pasillo::core::link::kLinkKeySize] = {};
  std::string error;
  if (!pasillo::load_link_key(path, key, &error)) {
    pasillo::fuzz::check_one_line_error(error, path);
    return 0;
  }
  // What was accepted: the hex digits in the file, in order, are the key's bytes.
  std::string digits;
  for (size_t i = 0; i < size; ++i) {
    if (hex_value(static_cast<char>(data[i])) >= 0) digits += static_cast<char>(data[i]);
  }
  PASILLO_FUZZ_CHECK(digits.size() == 2 * sizeof(key));
  for (size_t i = 0; i < sizeof(key); ++i) {
    PASILLO_FUZZ_CHECK(key[i] == (hex_value(digits[2 * i]) << 4 | hex_value(digits[2 * i + 1])));
  }
  return 0;
}
