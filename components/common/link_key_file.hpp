// Reads a link signing key file (pasillo-gateway and pasillo-firmware-host): 64 hex digits (32
// random bytes, as `head -c 32 /dev/urandom | xxd -p -c 64` writes them), a regular file that
// others cannot read or write. Errors are one line naming the file.
#ifndef PASILLO_COMPONENTS_COMMON_LINK_KEY_FILE_HPP
#define PASILLO_COMPONENTS_COMMON_LINK_KEY_FILE_HPP

#include <cstdint>
#include <string>

#include "core/link/message_signing.hpp"

namespace pasillo {

/// Fills key[32] from `path`; false with *error "<path>: <reason>".
bool load_link_key(const std::string& path, uint8_t key[core::link::kLinkKeySize],
                   std::string* error);

}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_LINK_KEY_FILE_HPP
