// recover(): the linear scan's messages, attachments and metadata into McapWriter.
#include "components/common/mcap/recover.hpp"

#include <algorithm>
#include <set>

#include "components/common/mcap/writer.hpp"

namespace pasillo {
namespace mcap {

bool recover(McapReader& reader, const std::string& out_path, RecoveryReport& report,
             std::string& error) {
  report = RecoveryReport();
  report.input_bytes = reader.file_size();
  report.problems = reader.scan_problems();
  report.unreadable_bytes = reader.unreadable_bytes();
  const std::vector<ChunkIndex>& chunks = reader.scanned_chunks();
  report.chunks_found = chunks.size();

  WriterOptions options;
  options.profile = reader.header().profile;
  options.library = reader.header().library;
  uint64_t largest = 0;
  for (const ChunkIndex& c : chunks) largest = std::max(largest, c.uncompressed_size);
  if (largest > 0) options.chunk_size = largest;
  if (!chunks.empty() && !parse_compression(chunks.front().compression, options.compression)) {
    options.compression = Compression::kZstd;
  }
  McapWriter writer;
  if (!writer.open(out_path, options)) {
    error = writer.error();
    return false;
  }
  for (const AttachmentIndex& index : reader.scanned_attachments()) {
    Attachment a;
    if (!reader.read_attachment(index, a)) {
      report.problems.push_back(reader.error());
      continue;
    }
    if (!writer.add_attachment(a.name, a.media_type, a.log_time, a.create_time, a.data)) break;
    ++report.attachments_kept;
  }
  for (const MetadataIndex& index : reader.scanned_metadata()) {
    Metadata m;
    if (!reader.read_metadata(index, m)) {
      report.problems.push_back(reader.error());
      continue;
    }
    if (!writer.add_metadata(m.name, m.metadata)) break;
    ++report.metadata_kept;
  }
  // Input ids to the writer's (which numbers them 1, 2, ... as they come).
  std::map<uint16_t, uint16_t> schema_ids;
  std::map<uint16_t, uint16_t> channel_ids;
  auto add_schema = [&](const Schema* s) -> uint16_t {
    if (!s) return 0;
    auto it = schema_ids.find(s->id);
    if (it != schema_ids.end()) return it->second;
    const uint16_t id =
        writer.add_schema(s->name, s->encoding, std::string(s->data.begin(), s->data.end()));
    schema_ids[s->id] = id;
    return id;
  };
  std::set<uint64_t> chunks_read;
  bool written = writer.error().empty();
  reader.for_each_scanned_message([&](const MessageRef& ref) {
    const MessageView& m = ref.message;
    if (!ref.channel) {
      ++report.messages_without_channel;
      return true;
    }
    auto it = channel_ids.find(m.channel_id);
    if (it == channel_ids.end()) {
      const uint16_t schema = add_schema(ref.schema);
      const uint16_t id = writer.add_channel(schema, ref.channel->topic,
                                             ref.channel->message_encoding, ref.channel->metadata);
      it = channel_ids.emplace(m.channel_id, id).first;
    }
    if (it->second == 0 ||
        !writer.write(it->second, m.sequence, m.log_time, m.publish_time, m.data, m.size)) {
      written = false;
      return false;
    }
    if (report.messages_kept == 0 || m.log_time < report.first_log_time) {
      report.first_log_time = m.log_time;
    }
    if (report.messages_kept == 0 || m.log_time > report.last_log_time) {
      report.last_log_time = m.log_time;
    }
    ++report.messages_kept;
    ++report.messages_per_topic[ref.channel->topic];
    if (ref.chunk_offset != 0) chunks_read.insert(ref.chunk_offset);
    return true;
  });
  report.chunks_kept = chunks_read.size();
  // Channels without a readable message are kept too (their topic was recorded).
  for (const auto& kv : reader.channels()) {
    if (!written || channel_ids.count(kv.first)) continue;
    const Schema* schema = nullptr;
    auto s = reader.schemas().find(kv.second.schema_id);
    if (s != reader.schemas().end()) schema = &s->second;
    channel_ids[kv.first] = writer.add_channel(add_schema(schema), kv.second.topic,
                                               kv.second.message_encoding, kv.second.metadata);
  }
  if (!writer.close() || !written) {
    error = writer.error().empty() ? out_path + ": write failed" : writer.error();
    return false;
  }
  return true;
}

}  // namespace mcap
}  // namespace pasillo
