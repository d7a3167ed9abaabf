// Where McapReader's bytes come from: a file read piece by piece with pread (a
// long flight is never read whole into memory), or bytes already in memory (the
// fuzz target, tests).
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_SOURCE_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_SOURCE_HPP

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "components/common/mcap/records.hpp"

namespace pasillo {
namespace mcap {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// [bytes] as found when opened.
  virtual uint64_t size() const = 0;
  /// Exactly `size` bytes from `offset` into `out`; false when they are not all there.
  virtual bool read(uint64_t offset, std::size_t size, uint8_t* out) = 0;
};

/// The file at `path`, or null with `error` ("PATH: cannot open: why").
std::unique_ptr<ByteSource> open_file_source(const std::string& path, std::string& error);
/// Bytes in memory (moved in).
std::unique_ptr<ByteSource> memory_source(Bytes bytes);

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_SOURCE_HPP
