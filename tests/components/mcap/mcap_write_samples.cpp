// Writes the sample recording with each compression (sample_none.mcap,
// sample_zstd.mcap, sample_lz4.mcap) and manifest.json (per message: topic,
// sequence, log time, FNV-1a 64 of its bytes, in file order) into a folder, for
// the independent reader test and the fuzz seed.
// Usage: mcap_write_samples OUT_DIR [MESSAGES]
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tests/components/mcap/mcap_sample.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mcap_write_samples OUT_DIR [MESSAGES]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const uint32_t count = argc > 2 ? static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10)) : 900;
  using pasillo::mcap::Compression;
  std::vector<pasillo::mcap_test::SampleMessage> written;
  for (Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    const std::string name = c == Compression::kNone ? "none" : pasillo::mcap::compression_name(c);
    pasillo::mcap::McapWriter writer;
    written =
        pasillo::mcap_test::write_sample(writer, dir + "/sample_" + name + ".mcap", c, 4096, count);
    if (written.size() != count) {
      std::fprintf(stderr, "mcap_write_samples: %s\n", writer.error().c_str());
      return 1;
    }
  }
  std::ofstream manifest(dir + "/manifest.json");
  manifest << "{\n  \"files\": [\"sample_none.mcap\", \"sample_zstd.mcap\", \"sample_lz4.mcap\"],\n"
           << "  \"profile\": \"ros2\",\n  \"topics\": {";
  for (int i = 0; i < 3; ++i) {
    const auto& t = pasillo::mcap_test::sample_topics()[i];
    manifest << (i ? ", " : "") << "\"" << t.topic << "\": \"" << t.schema << "\"";
  }
  manifest << "},\n  \"messages\": [\n";
  for (std::size_t i = 0; i < written.size(); ++i) {
    const auto& m = written[i];
    char line[200];
    std::snprintf(line, sizeof(line),
                  "    {\"topic\": \"%s\", \"sequence\": %" PRIu32 ", \"log_time\": \"%" PRIu64
                  "\", \"fnv\": \"%016" PRIx64 "\"}%s\n",
                  pasillo::mcap_test::sample_topics()[m.channel_id - 1].topic, m.sequence,
                  m.log_time, pasillo::mcap_test::fnv1a64(m.data),
                  i + 1 < written.size() ? "," : "");
    manifest << line;
  }
  manifest << "  ]\n}\n";
  return manifest ? 0 : 1;
}
