// Chunk compression for MCAP: zstd (libzstd), lz4 in its frame format (liblz4's
// lz4frame, as the specification requires) or none.
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_COMPRESSION_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_COMPRESSION_HPP

#include <cstddef>
#include <cstdint>
#include <string>

#include "components/common/mcap/records.hpp"

namespace pasillo {
namespace mcap {

enum class Compression { kNone, kZstd, kLz4 };

/// The Chunk record's compression string: "", "zstd" or "lz4".
const char* compression_name(Compression compression);

/// "none" (or ""), "zstd", "lz4" -> the enum; false for anything else.
bool parse_compression(const std::string& name, Compression& compression);

/// Compresses `size` bytes into `out` (replacing its content); false with `error`.
bool compress(Compression compression, const uint8_t* data, std::size_t size, Bytes& out,
              std::string& error);

/// Decompresses a chunk's records of the named compression into exactly
/// `uncompressed_size` bytes in `out`; false with `error` otherwise.
bool decompress(const std::string& name, const uint8_t* data, std::size_t size,
                std::size_t uncompressed_size, Bytes& out, std::string& error);

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_COMPRESSION_HPP
