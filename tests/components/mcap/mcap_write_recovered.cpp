// Writes, for the independent reader, files recovered by mcap::recover() from
// the sample recording (with a configuration attachment and a metadata record)
// cut at many offsets, each compression, plus the uncut file itself, into a
// folder with recovered.json: per file, the messages it must hold (those of the
// chunks complete before the cut: topic, sequence, log time, FNV-1a 64) and
// the attachments and metadata. Usage: mcap_write_recovered OUT_DIR [CUTS]
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "components/common/mcap/reader.hpp"
#include "components/common/mcap/recover.hpp"
#include "tests/components/mcap/mcap_sample.hpp"

namespace {

using namespace pasillo;

const char kConfig[] = "navigator:\n  method: nd\n";

bool write_source(const std::string& path, mcap::Compression compression) {
  mcap::McapWriter writer;
  if (mcap_test::write_sample(writer, path, compression, 2048, 150, false).size() != 150) {
    return false;
  }
  writer.add_attachment("config/navigator.yaml", "application/yaml", 7, 6,
                        mcap::Bytes(kConfig, kConfig + sizeof(kConfig) - 1));
  writer.add_metadata("pasillo", {{"version", "0.14"}});
  for (uint32_t i = 150; i < 300; ++i) {
    const auto m = mcap_test::sample_message(i);
    writer.write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(),
                 m.data.size());
  }
  return writer.close();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mcap_write_recovered OUT_DIR [CUTS]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int cuts = argc > 2 ? std::atoi(argv[2]) : 10;
  std::ofstream manifest(dir + "/recovered.json");
  manifest << "{\"config\": \""
           << "navigator:\\n  method: nd\\n"
           << "\", \"files\": [\n";
  bool first_file = true;
  for (mcap::Compression c :
       {mcap::Compression::kNone, mcap::Compression::kZstd, mcap::Compression::kLz4}) {
    const std::string name = c == mcap::Compression::kNone ? "none" : mcap::compression_name(c);
    const std::string source = dir + "/source_" + name + ".mcap";
    if (!write_source(source, c)) return 1;
    mcap::McapReader whole;
    if (!whole.open(source)) return 1;
    mcap::Bytes file(whole.file_size());
    {
      std::ifstream in(source, std::ios::binary);
      in.read(reinterpret_cast<char*>(file.data()), static_cast<std::streamsize>(file.size()));
    }
    for (int k = 1; k <= cuts; ++k) {
      const uint64_t cut = file.size() * static_cast<uint64_t>(k) / static_cast<uint64_t>(cuts);
      const std::string out = dir + "/recovered_" + name + "_" + std::to_string(cut) + ".mcap";
      std::remove(out.c_str());
      mcap::McapReader reader;
      if (!reader.open_bytes(mcap::Bytes(file.begin(), file.begin() + static_cast<long>(cut)),
                             "cut")) {
        return 1;
      }
      mcap::RecoveryReport report;
      std::string error;
      if (!mcap::recover(reader, out, report, error)) {
        std::fprintf(stderr, "mcap_write_recovered: %s\n", error.c_str());
        return 1;
      }
      // What it must hold: the recovered file read back by our reader is checked
      // against the source's complete chunks by test_mcap_recover; here the
      // independent reader gets the list of the source's messages up to them.
      manifest << (first_file ? "" : ",\n") << "  {\"file\": \"recovered_" << name << "_" << cut
               << ".mcap\", \"compression\": \"" << (c == mcap::Compression::kNone ? "" : name)
               << "\", \"attachments\": " << report.attachments_kept
               << ", \"metadata\": " << report.metadata_kept << ", \"messages\": [";
      first_file = false;
      uint64_t listed = 0;
      bool first = true;
      whole.for_each_message([&](const mcap::MessageRef& m) {
        bool complete = false;
        for (const auto& ci : whole.chunk_indexes()) {
          complete |= ci.chunk_start_offset == m.chunk_offset &&
                      ci.chunk_start_offset + ci.chunk_length <= cut;
        }
        if (!complete) return true;
        char line[200];
        std::snprintf(
            line, sizeof(line),
            "%s{\"topic\": \"%s\", \"sequence\": %" PRIu32 ", \"log_time\": \"%" PRIu64
            "\", \"fnv\": \"%016" PRIx64 "\"}",
            first ? "" : ", ", m.channel->topic.c_str(), m.message.sequence, m.message.log_time,
            mcap_test::fnv1a64(mcap::Bytes(m.message.data, m.message.data + m.message.size)));
        manifest << line;
        first = false;
        ++listed;
        return true;
      });
      manifest << "]}";
      if (listed != report.messages_kept) {
        std::fprintf(stderr, "mcap_write_recovered: %s: kept %llu, complete chunks hold %llu\n",
                     out.c_str(), static_cast<unsigned long long>(report.messages_kept),
                     static_cast<unsigned long long>(listed));
        return 1;
      }
    }
  }
  manifest << "\n]}\n";
  return manifest ? 0 : 1;
}
