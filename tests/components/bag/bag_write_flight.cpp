// Writes a flight as `pasillo record` would (bag_recording.hpp): SECONDS of
// 40 Hz LaserScans of 1081 ranges and 20 Hz yaw commands, generated CDR, two
// configuration attachments, the recorder's default chunk size, into
// OUT_DIR/flight_{none,zstd,lz4}.mcap (or only COMPRESSION). For the streaming
// measurements of docs/PERFORMANCE.md and by-hand checks of `pasillo bag`; the scans
// on /scan, or on SCAN_TOPIC (/scan_filtered: what `pasillo-viewer --bag` draws).
// Usage: bag_write_flight OUT_DIR SECONDS [none|zstd|lz4 [SCAN_TOPIC]]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/components/bag/bag_recording.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bag_write_flight OUT_DIR SECONDS [none|zstd|lz4 [SCAN_TOPIC]]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const uint32_t scans = static_cast<uint32_t>(std::strtod(argv[2], nullptr) * 40.0);
  using pasillo::mcap::Compression;
  for (Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    const std::string name = c == Compression::kNone ? "none" : pasillo::mcap::compression_name(c);
    if (argc > 3 && name != argv[3]) continue;
    pasillo::mcap::McapWriter writer;
    const std::string path = dir + "/flight_" + name + ".mcap";
    const auto r = pasillo::bag_test::write_recording(writer, path, c, scans, 768 * 1024, true,
                                                      argc > 4 ? argv[4] : "/scan");
    if (r.scans != scans || !writer.error().empty()) {
      std::fprintf(stderr, "bag_write_flight: %s\n", writer.error().c_str());
      return 1;
    }
    std::printf("%s: %u scans, %u yaw commands\n", path.c_str(), r.scans, r.yaws);
  }
  return 0;
}
