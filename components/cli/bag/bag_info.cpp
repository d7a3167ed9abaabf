// `pasillo bag info`: the summary's figures (or the linear scan's for a file
// without summary), as text or JSON. A topic's rate is its message count over
// the recording's duration (first to last message of any topic).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>

#include "components/cli/bag/bag.hpp"
#include "components/cli/bag/bag_open.hpp"
#include "components/common/one_line.hpp"

namespace pasillo {
namespace cli {
namespace {

using nlohmann::ordered_json;

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

ordered_json info_json(mcap::McapReader& reader) {
  const bool summary = reader.has_summary() && reader.statistics() != nullptr;
  const mcap::Statistics stats = summary ? *reader.statistics() : reader.scanned_statistics();
  const std::vector<mcap::ChunkIndex>& chunks =
      summary ? reader.chunk_indexes() : reader.scanned_chunks();
  const double duration_s =
      stats.message_count > 0
          ? static_cast<double>(stats.message_end_time - stats.message_start_time) * 1e-9
          : 0.0;
  ordered_json j;
  j["file"] = reader.name();
  j["size_bytes"] = reader.file_size();
  j["profile"] = reader.header().profile;
  j["library"] = reader.header().library;
  j["summary"] = summary;
  j["start_ns"] = stats.message_start_time;
  j["end_ns"] = stats.message_end_time;
  j["start"] = iso_utc(stats.message_start_time);
  j["end"] = iso_utc(stats.message_end_time);
  j["duration_s"] = duration_s;
  j["message_count"] = stats.message_count;
  j["chunk_count"] = chunks.size();
  std::map<std::string, uint64_t> by_compression;
  uint64_t compressed = 0;
  uint64_t uncompressed = 0;
  for (const mcap::ChunkIndex& c : chunks) {
    ++by_compression[c.compression.empty() ? "none" : c.compression];
    compressed += c.compressed_size;
    uncompressed += c.uncompressed_size;
  }
  j["compression"] = ordered_json::object();
  for (const auto& kv : by_compression) j["compression"][kv.first] = kv.second;
  j["chunks_compressed_bytes"] = compressed;
  j["chunks_uncompressed_bytes"] = uncompressed;
  j["topics"] = ordered_json::array();
  for (const auto& kv : reader.channels()) {
    const mcap::Channel& channel = kv.second;
    auto schema = reader.schemas().find(channel.schema_id);
    auto count = stats.channel_message_counts.find(channel.id);
    const uint64_t n = count == stats.channel_message_counts.end() ? 0 : count->second;
    ordered_json t;
    t["topic"] = channel.topic;
    t["type"] = schema == reader.schemas().end() ? "" : schema->second.name;
    t["message_encoding"] = channel.message_encoding;
    t["count"] = n;
    t["rate_hz"] = duration_s > 0 ? static_cast<double>(n) / duration_s : 0.0;
    j["topics"].push_back(t);
  }
  j["attachments"] = ordered_json::array();
  for (const mcap::AttachmentIndex& a : reader.attachment_indexes()) {
    j["attachments"].push_back({{"name", a.name},
                                {"media_type", a.media_type},
                                {"size_bytes", a.data_size},
                                {"log_time_ns", a.log_time},
                                {"create_time_ns", a.create_time}});
  }
  j["metadata"] = ordered_json::array();
  for (const mcap::MetadataIndex& index : reader.metadata_indexes()) {
    mcap::Metadata m;
    ordered_json entry{{"name", index.name}, {"metadata", ordered_json::object()}};
    if (reader.read_metadata(index, m)) {
      for (const auto& kv : m.metadata) entry["metadata"][kv.first] = kv.second;
    }
    j["metadata"].push_back(entry);
  }
  j["problems"] = summary ? std::vector<std::string>() : reader.scan_problems();
  return j;
}

void print_text(const ordered_json& j, std::ostream& out) {
  const auto s = [](const ordered_json& v) { return one_line(v.get<std::string>()); };
  const auto u = [](const ordered_json& v) { return v.get<uint64_t>(); };
  out << "file:         " << s(j["file"]) << "\n";
  out << "size:         " << u(j["size_bytes"]) << " bytes ("
      << fixed(static_cast<double>(u(j["size_bytes"])) / (1 << 20), 1) << " MiB)\n";
  out << "profile:      " << s(j["profile"]) << " (library " << s(j["library"]) << ")\n";
  if (!j["summary"].get<bool>()) {
    out << "summary:      none (cut file?): figures from a linear scan; pasillo bag recover "
           "rewrites it\n";
  }
  out << "start:        " << s(j["start"]) << " (" << u(j["start_ns"]) << " ns)\n";
  out << "end:          " << s(j["end"]) << " (" << u(j["end_ns"]) << " ns)\n";
  out << "duration:     " << fixed(j["duration_s"].get<double>(), 3) << " s\n";
  out << "messages:     " << u(j["message_count"]) << "\n";
  out << "chunks:       " << u(j["chunk_count"]);
  for (auto it = j["compression"].begin(); it != j["compression"].end(); ++it) {
    out << ", " << it.value().get<uint64_t>() << " " << it.key();
  }
  const uint64_t unc = u(j["chunks_uncompressed_bytes"]);
  out << " (" << u(j["chunks_compressed_bytes"]) << " of " << unc << " bytes";
  if (unc > 0) {
    out << ", "
        << fixed(100.0 * static_cast<double>(u(j["chunks_compressed_bytes"])) /
                     static_cast<double>(unc),
                 1)
        << " %";
  }
  out << ")\n";
  out << "topics:       " << j["topics"].size() << "\n";
  for (const auto& t : j["topics"]) {
    out << "  " << s(t["topic"]) << "  " << s(t["type"]) << "  " << u(t["count"]) << " messages  "
        << fixed(t["rate_hz"].get<double>(), 2) << " Hz\n";
  }
  out << "attachments:  " << j["attachments"].size() << "\n";
  for (const auto& a : j["attachments"]) {
    out << "  " << s(a["name"]) << "  " << s(a["media_type"]) << "  " << u(a["size_bytes"])
        << " bytes\n";
  }
  out << "metadata:     " << j["metadata"].size() << "\n";
  for (const auto& m : j["metadata"]) {
    out << "  " << s(m["name"]) << ":";
    for (auto it = m["metadata"].begin(); it != m["metadata"].end(); ++it) {
      out << " " << it.key() << "=" << one_line(it.value().get<std::string>());
    }
    out << "\n";
  }
  for (const auto& p : j["problems"]) out << "problem:      " << s(p) << "\n";
}

}  // namespace

int run_bag_info(const std::string& path, bool json, std::ostream& out, std::ostream& err) {
  mcap::McapReader reader;
  if (!open_recording(reader, path, err)) return 2;
  const ordered_json j = info_json(reader);
  if (json) {
    out << j.dump(2, ' ', false, ordered_json::error_handler_t::replace) << "\n";
  } else {
    print_text(j, out);
  }
  return 0;
}

}  // namespace cli
}  // namespace pasillo
