// Names of status codes.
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

}  // namespace core
}  // namespace pasillo
