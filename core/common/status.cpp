// Names of status codes and the ConfigCheck result.
#include "core/common/status.hpp"

namespace pasillo {
namespace core {

const char* status_name(Status status) {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kInvalidArgument: return "invalid_argument";
    case Status::kBufferTooSmall: return "buffer_too_small";
    case Status::kNoValidData: return "no_valid_data";
    case Status::kMalformed: return "malformed";
    case Status::kChecksum: return "checksum";
    case Status::kIncomplete: return "incomplete";
    case Status::kNoWorkspace: return "no_workspace";
  }
  return "unknown";
}

namespace {

void copy_text(char* out, size_t capacity, const char* text) {
  size_t n = 0;
  if (text != nullptr) {
    for (; n + 1 < capacity && text[n] != '\0'; ++n) out[n] = text[n];
  }
  out[n] = '\0';
}

}  // namespace

ConfigCheck ConfigCheck::ok() {
  ConfigCheck c;
  c.field[0] = '\0';
  c.reason[0] = '\0';
  return c;
}

ConfigCheck ConfigCheck::fail(const char* f, const char* r) {
  ConfigCheck c;
  copy_text(c.field, kConfigFieldCapacity, (f == nullptr || f[0] == '\0') ? "(config)" : f);
  copy_text(c.reason, kConfigReasonCapacity, r);
  return c;
}

ConfigCheck& ConfigCheck::prefixed(const char* prefix) {
  if (is_ok() || prefix == nullptr || prefix[0] == '\0') return *this;
  char path[kConfigFieldCapacity];
  size_t n = 0;
  for (const char* p = prefix; *p != '\0' && n + 1 < kConfigFieldCapacity; ++p) path[n++] = *p;
  for (const char* p = field; *p != '\0' && n + 1 < kConfigFieldCapacity; ++p) path[n++] = *p;
  path[n] = '\0';
  copy_text(field, kConfigFieldCapacity, path);
  return *this;
}

}  // namespace core
}  // namespace pasillo
