// A recorder stand-in for the kill -9 test: writes the bag tests' recording
// (bag_recording.hpp) as fast as it can, handing each chunk to the kernel
// (McapWriter::flush) every FLUSH_EVERY scans, until it is killed. It never
// closes the file, so what is left is what a killed recorder leaves.
// Usage: bag_write_until_killed PATH none|zstd|lz4 FLUSH_EVERY
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/components/bag/bag_recording.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bag_write_until_killed PATH none|zstd|lz4 FLUSH_EVERY\n");
    return 2;
  }
  pasillo::mcap::Compression compression;
  if (!pasillo::mcap::parse_compression(argv[2], compression)) return 2;
  const uint32_t flush_every = static_cast<uint32_t>(std::strtoul(argv[3], nullptr, 10));
  pasillo::mcap::McapWriter writer;
  pasillo::bag_test::RecordingChannels channels;
  pasillo::bag_test::Recording r;
  if (!pasillo::bag_test::begin_recording(writer, argv[1], compression, 64 * 1024, channels)) {
    std::fprintf(stderr, "bag_write_until_killed: %s\n", writer.error().c_str());
    return 1;
  }
  for (uint32_t i = 0;; ++i) {
    if (!pasillo::bag_test::write_step(writer, channels, i, r)) return 1;
    if (flush_every > 0 && i % flush_every == flush_every - 1 && !writer.flush()) return 1;
  }
}
