// McapReader: the summary from the end of the file, chunks one at a time
// through the chunk indexes, and a streaming linear scan for recovery and checks.
#include "components/common/mcap/reader.hpp"

#include <algorithm>
#include <memory>
#include <queue>

#include "components/common/mcap/compression.hpp"

namespace pasillo {
namespace mcap {
namespace {

// Room for a Chunk record's own fields around its compressed records.
constexpr uint64_t kChunkFieldsAllowance = 4096;
constexpr std::size_t kCrcBlock = 1u << 20;

// One record at `pos` of `bytes` in memory (opcode, content), if it is complete.
struct RecordAt {
  uint8_t opcode = 0;
  const uint8_t* content = nullptr;
  uint64_t size = 0;   // content length
  uint64_t total = 0;  // prefix + content
};

bool record_at(const uint8_t* bytes, uint64_t length, uint64_t pos, RecordAt& r) {
  if (pos > length || length - pos < kRecordPrefixSize) return false;
  r.opcode = bytes[pos];
  r.size = load_u64(bytes + pos + 1);
  if (r.size > length - pos - kRecordPrefixSize) return false;
  r.content = bytes + pos + kRecordPrefixSize;
  r.total = kRecordPrefixSize + r.size;
  return true;
}

std::string hex32(uint32_t v) {
  static const char digits[] = "0123456789abcdef";
  std::string s = "0x";
  for (int i = 7; i >= 0; --i) s += digits[(v >> (4 * i)) & 0xFu];
  return s;
}

void sort_by_log_time(std::vector<RecordedMessage>& messages) {
  std::stable_sort(
      messages.begin(), messages.end(),
      [](const RecordedMessage& a, const RecordedMessage& b) { return a.log_time < b.log_time; });
}

MessageCallback collect_into(std::vector<RecordedMessage>& out) {
  return [&out](const MessageRef& ref) {
    const MessageView& m = ref.message;
    out.push_back(RecordedMessage{m.channel_id, m.sequence, m.log_time, m.publish_time,
                                  Bytes(m.data, m.data + m.size), ref.chunk_offset,
                                  ref.record_offset});
    return true;
  };
}

// A record allowed in a chunk and well formed (nothing kept).
bool valid_in_chunk(const RecordAt& r) {
  switch (static_cast<Opcode>(r.opcode)) {
    case Opcode::kSchema: {
      Schema s;
      return decode(r.content, r.size, s);
    }
    case Opcode::kChannel: {
      Channel c;
      return decode(r.content, r.size, c);
    }
    case Opcode::kMessage: {
      MessageView m;
      return decode(r.content, r.size, m);
    }
    default: return false;
  }
}

}  // namespace

void McapReader::problem(std::vector<std::string>& problems, uint64_t offset,
                         const std::string& what) {
  std::string line = name_ + ": offset " + std::to_string(offset) + ": " + what;
  for (char& c : line) {
    if (static_cast<unsigned char>(c) < 0x20) c = '?';  // strings from the file stay one line
  }
  problems.push_back(line);
}

bool McapReader::open(const std::string& path, const ReaderOptions& options) {
  *this = McapReader();
  std::unique_ptr<ByteSource> source = open_file_source(path, error_);
  if (!source) {
    for (char& c : error_) {
      if (static_cast<unsigned char>(c) < 0x20) c = '?';
    }
    return false;
  }
  return start(std::move(source), path, options);
}

bool McapReader::open_bytes(Bytes bytes, const std::string& name, const ReaderOptions& options) {
  *this = McapReader();
  return start(memory_source(std::move(bytes)), name, options);
}

bool McapReader::start(std::unique_ptr<ByteSource> source, const std::string& name,
                       const ReaderOptions& options) {
  source_ = std::move(source);
  name_ = name;
  options_ = options;
  uint8_t magic[sizeof(kMagic)];
  if (!source_->read(0, sizeof(magic), magic) ||
      !std::equal(kMagic, kMagic + sizeof(kMagic), magic)) {
    std::vector<std::string> line;
    problem(line, 0, "not an MCAP file (no magic)");
    error_ = line.front();
    return false;
  }
  Record r;
  if (!read_prefix(sizeof(kMagic), r) || r.opcode != static_cast<uint8_t>(Opcode::kHeader) ||
      r.size > options_.max_chunk_size || !read_content(sizeof(kMagic), r, content_) ||
      !decode(content_.data(), content_.size(), header_)) {
    std::vector<std::string> line;
    problem(line, sizeof(kMagic), "no complete Header record");
    error_ = line.front();
    return false;
  }
  data_start_ = sizeof(kMagic) + r.total;
  read_summary();
  return true;
}

bool McapReader::read_prefix(uint64_t pos, Record& r) {
  const uint64_t size = source_->size();
  uint8_t prefix[kRecordPrefixSize];
  if (pos > size || size - pos < kRecordPrefixSize ||
      !source_->read(pos, kRecordPrefixSize, prefix)) {
    return false;
  }
  r.opcode = prefix[0];
  r.size = load_u64(prefix + 1);
  if (r.size > size - pos - kRecordPrefixSize) return false;  // cut inside the record
  r.total = kRecordPrefixSize + r.size;
  return true;
}

bool McapReader::read_content(uint64_t pos, const Record& r, Bytes& out) {
  out.resize(static_cast<std::size_t>(r.size));
  note_buffers();
  return source_->read(pos + kRecordPrefixSize, out.size(), out.data());
}

bool McapReader::crc_through(uint64_t pos, uint64_t size, uint32_t& crc) {
  block_.resize(static_cast<std::size_t>(std::min<uint64_t>(size, kCrcBlock)));
  note_buffers();
  while (size > 0) {
    const std::size_t n = static_cast<std::size_t>(std::min<uint64_t>(size, block_.size()));
    if (!source_->read(pos, n, block_.data())) return false;
    crc = crc32(block_.data(), n, crc);
    pos += n;
    size -= n;
  }
  return true;
}

void McapReader::note_buffers() {
  const uint64_t held = content_.capacity() + records_.capacity() + block_.capacity();
  peak_buffer_ = std::max(peak_buffer_, held);
}

void McapReader::read_summary() {
  const uint64_t size = source_->size();
  if (size < 2 * sizeof(kMagic) + kFooterRecordSize) {
    problem(summary_problems_, size, "file too short for Footer and magic (cut?)");
    return;
  }
  uint8_t tail[kFooterRecordSize + sizeof(kMagic)];
  const uint64_t footer_pos = size - sizeof(kMagic) - kFooterRecordSize;
  if (!source_->read(footer_pos, sizeof(tail), tail)) {
    problem(summary_problems_, footer_pos, "cannot read the Footer");
    return;
  }
  if (!std::equal(kMagic, kMagic + sizeof(kMagic), tail + kFooterRecordSize)) {
    problem(summary_problems_, size, "file does not end with Footer and magic (cut?)");
    return;
  }
  Footer footer;
  if (tail[0] != static_cast<uint8_t>(Opcode::kFooter) || load_u64(tail + 1) != 20 ||
      !decode(tail + kRecordPrefixSize, 20, footer)) {
    problem(summary_problems_, footer_pos, "no Footer record before the closing magic");
    return;
  }
  if (footer.summary_start == 0) return;  // a file without summary
  const uint64_t group_end = footer.summary_offset_start ? footer.summary_offset_start : footer_pos;
  if (footer.summary_start < data_start_ || footer.summary_start > group_end ||
      group_end > footer_pos) {
    problem(summary_problems_, footer_pos, "Footer's summary offsets point outside the file");
    return;
  }
  const uint64_t crc_end = footer_pos + kRecordPrefixSize + 16;
  if (crc_end - footer.summary_start > options_.max_summary_size) {
    problem(summary_problems_, footer.summary_start,
            "summary of " + std::to_string(crc_end - footer.summary_start) +
                " bytes is larger than " + std::to_string(options_.max_summary_size));
    return;
  }
  // The summary and the summary offsets, up to the Footer's CRC field.
  Bytes summary(static_cast<std::size_t>(crc_end - footer.summary_start));
  peak_buffer_ = std::max<uint64_t>(peak_buffer_, summary.size());
  if (!source_->read(footer.summary_start, summary.size(), summary.data())) {
    problem(summary_problems_, footer.summary_start, "cannot read the summary");
    return;
  }
  if (footer.summary_crc != 0) {
    const uint32_t crc = crc32(summary.data(), summary.size());
    if (crc != footer.summary_crc) {
      problem(
          summary_problems_, footer.summary_start,
          "summary CRC " + hex32(crc) + " differs from the Footer's " + hex32(footer.summary_crc));
      return;
    }
  }
  const uint64_t base = footer.summary_start;
  const uint64_t length = group_end - base;
  RecordAt r;
  for (uint64_t pos = 0; pos < length; pos += r.total) {
    if (!record_at(summary.data(), length, pos, r)) {
      problem(summary_problems_, base + pos, "summary record runs past the summary");
      return;
    }
    bool ok = true;
    switch (static_cast<Opcode>(r.opcode)) {
      case Opcode::kSchema: {
        Schema s;
        ok = decode(r.content, r.size, s);
        summary_schemas_[s.id] = s;
        break;
      }
      case Opcode::kChannel: {
        Channel c;
        ok = decode(r.content, r.size, c);
        summary_channels_[c.id] = c;
        break;
      }
      case Opcode::kStatistics:
        ok = decode(r.content, r.size, statistics_);
        has_statistics_ = ok;
        break;
      case Opcode::kChunkIndex: {
        ChunkIndex c;
        ok = decode(r.content, r.size, c);
        summary_chunks_.push_back(c);
        break;
      }
      case Opcode::kAttachmentIndex: {
        AttachmentIndex a;
        ok = decode(r.content, r.size, a);
        summary_attachments_.push_back(a);
        break;
      }
      case Opcode::kMetadataIndex: {
        MetadataIndex m;
        ok = decode(r.content, r.size, m);
        summary_metadata_.push_back(m);
        break;
      }
      default: break;
    }
    if (!ok) {
      problem(summary_problems_, base + pos,
              "summary record with opcode " + std::to_string(r.opcode) + " is malformed");
      return;
    }
  }
  std::sort(summary_chunks_.begin(), summary_chunks_.end(),
            [](const ChunkIndex& a, const ChunkIndex& b) {
              return a.chunk_start_offset < b.chunk_start_offset;
            });
  has_summary_ = true;
}

bool McapReader::keep_definition(ScanResult& into, uint8_t opcode, const uint8_t* content,
                                 uint64_t size) {
  if (static_cast<Opcode>(opcode) == Opcode::kSchema) {
    Schema s;
    const bool ok = decode(content, size, s);
    if (ok) into.schemas[s.id] = s;
    return ok;
  }
  Channel c;
  const bool ok = decode(content, size, c);
  if (ok) into.channels[c.id] = c;
  return ok;
}

void McapReader::count_message(ScanResult& into, const MessageView& m) {
  if (into.message_count == 0 || m.log_time < into.first_time) into.first_time = m.log_time;
  if (into.message_count == 0 || m.log_time > into.last_time) into.last_time = m.log_time;
  ++into.message_count;
  ++into.counts[m.channel_id];
}

bool McapReader::deliver(const MessageView& m, uint64_t chunk_offset, uint64_t record_offset,
                         const ScanResult& definitions, const MessageCallback& callback) {
  MessageRef ref;
  ref.message = m;
  ref.chunk_offset = chunk_offset;
  ref.record_offset = record_offset;
  auto channel = summary_channels_.find(m.channel_id);
  if (channel != summary_channels_.end()) {
    ref.channel = &channel->second;
  } else {
    auto found = definitions.channels.find(m.channel_id);
    if (found != definitions.channels.end()) ref.channel = &found->second;
  }
  if (ref.channel && ref.channel->schema_id != 0) {
    auto schema = summary_schemas_.find(ref.channel->schema_id);
    if (schema != summary_schemas_.end()) {
      ref.schema = &schema->second;
    } else {
      auto found = definitions.schemas.find(ref.channel->schema_id);
      if (found != definitions.schemas.end()) ref.schema = &found->second;
    }
  }
  return callback(ref);
}

bool McapReader::read_chunk(uint64_t offset, const Bytes* content, const MessageCallback* callback,
                            PendingChunk* seen, ScanResult& definitions,
                            std::vector<std::string>& problems, bool& stopped) {
  Record prefix;
  if (!content) {
    if (!read_prefix(offset, prefix) || prefix.opcode != static_cast<uint8_t>(Opcode::kChunk)) {
      problem(problems, offset, "no complete Chunk record here");
      return false;
    }
    if (prefix.size > options_.max_chunk_size + kChunkFieldsAllowance) {
      problem(problems, offset,
              "Chunk record of " + std::to_string(prefix.size) + " bytes is larger than " +
                  std::to_string(options_.max_chunk_size));
      return false;
    }
    if (!read_content(offset, prefix, content_)) {
      problem(problems, offset, "cannot read the Chunk record");
      return false;
    }
    content = &content_;
  }
  ChunkView chunk;
  if (!decode(content->data(), content->size(), chunk)) {
    problem(problems, offset, "Chunk record is malformed");
    return false;
  }
  if (seen) {
    ChunkIndex& f = seen->found;
    f.message_start_time = chunk.message_start_time;
    f.message_end_time = chunk.message_end_time;
    f.chunk_start_offset = offset;
    f.chunk_length = kRecordPrefixSize + content->size();
    f.compression = chunk.compression;
    f.compressed_size = chunk.records_size;
    f.uncompressed_size = chunk.uncompressed_size;
  }
  if (chunk.uncompressed_size > options_.max_chunk_size) {
    problem(problems, offset,
            "chunk of " + std::to_string(chunk.uncompressed_size) + " bytes is larger than " +
                std::to_string(options_.max_chunk_size));
    return false;
  }
  std::string why;
  const bool decompressed =
      decompress(chunk.compression, chunk.records, chunk.records_size,
                 static_cast<std::size_t>(chunk.uncompressed_size), records_, why);
  note_buffers();
  if (!decompressed) {
    problem(problems, offset, why);
    return false;
  }
  if (chunk.uncompressed_crc != 0) {
    const uint32_t crc = crc32(records_.data(), records_.size());
    if (crc != chunk.uncompressed_crc) {
      problem(problems, offset,
              "chunk CRC " + hex32(crc) + " differs from the recorded " +
                  hex32(chunk.uncompressed_crc));
      return false;
    }
  }
  // First every record whole and allowed, so that a chunk is read all or nothing.
  RecordAt r;
  for (uint64_t pos = 0; pos < records_.size(); pos += r.total) {
    if (!record_at(records_.data(), records_.size(), pos, r)) {
      problem(problems, offset, "record at " + std::to_string(pos) + " runs past the chunk's end");
      return false;
    }
    if (!valid_in_chunk(r)) {
      problem(problems, offset,
              "record at " + std::to_string(pos) + " in the chunk (opcode " +
                  std::to_string(r.opcode) + ") is malformed or not allowed in a chunk");
      return false;
    }
  }
  for (uint64_t pos = 0; pos < records_.size(); pos += r.total) {
    record_at(records_.data(), records_.size(), pos, r);
    if (r.opcode != static_cast<uint8_t>(Opcode::kMessage)) {
      keep_definition(definitions, r.opcode, r.content, r.size);
      continue;
    }
    MessageView m;
    decode(r.content, r.size, m);
    if (seen) {
      seen->messages[m.channel_id].emplace_back(pos, m.log_time);
      count_message(definitions, m);
      if (!definitions.first_offset.count(m.channel_id)) {
        definitions.first_offset[m.channel_id] = offset;
      }
    }
    if (callback && !deliver(m, offset, pos, definitions, *callback)) {
      stopped = true;
      return true;
    }
  }
  if (seen) seen->readable = true;
  return true;
}

void McapReader::finish_chunk(PendingChunk& chunk, ScanResult& into) {
  // Every message indexed, every index entry at a message of its channel and time.
  const uint64_t at = chunk.found.chunk_start_offset;
  if (chunk.readable) {
    for (const auto& kv : chunk.messages) {
      std::vector<std::pair<uint64_t, uint64_t>> in_chunk = kv.second;
      std::vector<std::pair<uint64_t, uint64_t>> indexed;
      auto index = chunk.indexes.find(kv.first);
      if (index != chunk.indexes.end()) {
        for (const auto& e : index->second.entries) indexed.emplace_back(e.second, e.first);
      }
      std::sort(in_chunk.begin(), in_chunk.end());
      std::sort(indexed.begin(), indexed.end());
      if (indexed != in_chunk) {
        problem(into.problems, at,
                "channel " + std::to_string(kv.first) + ": " + std::to_string(in_chunk.size()) +
                    " messages in the chunk, the Message Index lists " +
                    std::to_string(indexed.size()) + " other or different ones");
      }
    }
    for (const auto& kv : chunk.indexes) {
      if (!chunk.messages.count(kv.first) && !kv.second.entries.empty()) {
        problem(into.problems, at,
                "Message Index for channel " + std::to_string(kv.first) +
                    " lists messages the chunk does not have");
      }
    }
  }
  into.chunks.push_back(chunk.found);
  chunk = PendingChunk();
}

bool McapReader::scan(const MessageCallback* callback) {
  ScanResult res;
  PendingChunk pending;
  const uint64_t size = source_->size();
  uint32_t crc = 0;
  crc_through(0, data_start_, crc);  // magic and Header, read in start()
  uint64_t pos = data_start_;
  bool data_end = false;
  bool stopped = false;
  Record r;
  while (!data_end && !stopped && read_prefix(pos, r)) {
    const Opcode opcode = static_cast<Opcode>(r.opcode);
    if (opcode != Opcode::kMessageIndex && pending.active) finish_chunk(pending, res);
    const bool wanted = opcode != Opcode::kFooter && opcode <= Opcode::kDataEnd;
    const uint64_t limit =
        options_.max_chunk_size + (opcode == Opcode::kChunk ? kChunkFieldsAllowance : 0);
    if (!wanted || r.size > limit) {
      if (wanted) {
        problem(res.problems, pos,
                "record with opcode " + std::to_string(r.opcode) + " of " + std::to_string(r.size) +
                    " bytes is larger than " + std::to_string(limit) + ": skipped");
      }
      if (opcode == Opcode::kFooter) {
        data_end = true;  // a file written without Data End
        break;
      }
      if (!crc_through(pos, r.total, crc)) break;
      pos += r.total;
      continue;
    }
    if (!read_content(pos, r, content_)) break;
    const uint8_t* content = content_.data();
    bool ok = true;
    switch (opcode) {
      case Opcode::kSchema:
      case Opcode::kChannel: ok = keep_definition(res, r.opcode, content, r.size); break;
      case Opcode::kMessage: {
        MessageView m;
        ok = decode(content, r.size, m);
        if (!ok) break;
        count_message(res, m);
        if (!res.first_offset.count(m.channel_id)) res.first_offset[m.channel_id] = pos;
        if (callback && !deliver(m, 0, pos, res, *callback)) stopped = true;
        break;
      }
      case Opcode::kChunk:
        pending.active = true;
        read_chunk(pos, &content_, callback, &pending, res, res.problems, stopped);
        break;
      case Opcode::kMessageIndex: {
        MessageIndex index;
        ok = decode(content, r.size, index);
        if (ok && !pending.active) {
          problem(res.problems, pos, "Message Index not right after a chunk");
        } else if (ok) {
          pending.found.message_index_offsets[index.channel_id] = pos;
          pending.found.message_index_length += r.total;
          pending.indexes[index.channel_id] = index;
        }
        break;
      }
      case Opcode::kAttachment: {
        AttachmentView a;
        ok = decode(content, r.size, a);
        if (!ok) break;
        const uint32_t computed = attachment_crc(content, r.size);
        if (a.crc != 0 && a.crc != computed) {
          problem(res.problems, pos,
                  "attachment \"" + a.name + "\": CRC " + hex32(computed) +
                      " differs from the recorded " + hex32(a.crc));
        }
        res.attachments.push_back(
            AttachmentIndex{pos, r.total, a.log_time, a.create_time, a.size, a.name, a.media_type});
        break;
      }
      case Opcode::kMetadata: {
        Metadata m;
        ok = decode(content, r.size, m);
        if (ok) res.metadata.push_back(MetadataIndex{pos, r.total, m.name});
        break;
      }
      case Opcode::kDataEnd: {
        uint32_t recorded = 0;
        ok = decode_data_end(content, r.size, recorded);
        if (ok && recorded != 0 && crc != recorded) {
          problem(res.problems, pos,
                  "data section CRC " + hex32(crc) + " differs from Data End's " + hex32(recorded));
        }
        data_end = true;
        break;
      }
      case Opcode::kHeader: ok = false; break;
      default: break;  // summary records in the data section: skipped
    }
    if (!ok) {
      problem(res.problems, pos,
              "record with opcode " + std::to_string(r.opcode) + " is malformed; scan stops");
      break;
    }
    uint8_t prefix[kRecordPrefixSize];
    prefix[0] = r.opcode;
    for (int i = 0; i < 8; ++i) prefix[1 + i] = static_cast<uint8_t>((r.size >> (8 * i)) & 0xFFu);
    crc = crc32(prefix, sizeof(prefix), crc);
    crc = crc32(content_.data(), content_.size(), crc);
    pos += r.total;
  }
  if (pending.active) finish_chunk(pending, res);
  if (stopped) return false;
  if (!data_end) {
    res.unreadable = size - pos;
    problem(res.problems, pos,
            "data section ends without Data End (cut file?): " + std::to_string(res.unreadable) +
                " bytes unreadable");
  }
  if (!scanned_) {
    scan_ = std::move(res);
    scanned_ = true;
  }
  return true;
}

void McapReader::ensure_scanned() {
  if (!scanned_) scan(nullptr);
}

const std::map<uint16_t, Schema>& McapReader::schemas() {
  if (has_summary_) return summary_schemas_;
  ensure_scanned();
  return scan_.schemas;
}

const std::map<uint16_t, Channel>& McapReader::channels() {
  if (has_summary_) return summary_channels_;
  ensure_scanned();
  return scan_.channels;
}

const std::vector<ChunkIndex>& McapReader::scanned_chunks() {
  ensure_scanned();
  return scan_.chunks;
}

const std::vector<AttachmentIndex>& McapReader::scanned_attachments() {
  ensure_scanned();
  return scan_.attachments;
}

const std::vector<MetadataIndex>& McapReader::scanned_metadata() {
  ensure_scanned();
  return scan_.metadata;
}

Statistics McapReader::scanned_statistics() {
  ensure_scanned();
  Statistics s;
  s.message_count = scan_.message_count;
  s.schema_count = static_cast<uint16_t>(scan_.schemas.size());
  s.channel_count = static_cast<uint32_t>(scan_.channels.size());
  s.attachment_count = static_cast<uint32_t>(scan_.attachments.size());
  s.metadata_count = static_cast<uint32_t>(scan_.metadata.size());
  s.chunk_count = static_cast<uint32_t>(scan_.chunks.size());
  s.message_start_time = scan_.first_time;
  s.message_end_time = scan_.last_time;
  s.channel_message_counts = scan_.counts;
  return s;
}

const std::map<uint16_t, uint64_t>& McapReader::scanned_message_counts() {
  ensure_scanned();
  return scan_.counts;
}

const std::vector<AttachmentIndex>& McapReader::attachment_indexes() {
  if (has_summary_) return summary_attachments_;
  ensure_scanned();
  return scan_.attachments;
}

const std::vector<MetadataIndex>& McapReader::metadata_indexes() {
  if (has_summary_) return summary_metadata_;
  ensure_scanned();
  return scan_.metadata;
}

bool McapReader::read_attachment(const AttachmentIndex& index, Attachment& out) {
  std::vector<std::string> line;
  Record r;
  AttachmentView a;
  if (!read_prefix(index.offset, r) || r.opcode != static_cast<uint8_t>(Opcode::kAttachment)) {
    problem(line, index.offset, "no complete Attachment record here");
  } else if (r.size > options_.max_chunk_size) {
    problem(line, index.offset,
            "attachment larger than " + std::to_string(options_.max_chunk_size));
  } else if (!read_content(index.offset, r, content_) ||
             !decode(content_.data(), content_.size(), a)) {
    problem(line, index.offset, "Attachment record is malformed");
  } else if (a.crc != 0 && a.crc != attachment_crc(content_.data(), content_.size())) {
    problem(line, index.offset, "attachment \"" + a.name + "\": CRC differs from the recorded one");
  } else {
    out =
        Attachment{a.log_time, a.create_time, a.name, a.media_type, Bytes(a.data, a.data + a.size)};
    return true;
  }
  error_ = line.front();
  return false;
}

bool McapReader::read_metadata(const MetadataIndex& index, Metadata& out) {
  std::vector<std::string> line;
  Record r;
  if (!read_prefix(index.offset, r) || r.opcode != static_cast<uint8_t>(Opcode::kMetadata)) {
    problem(line, index.offset, "no complete Metadata record here");
  } else if (r.size > options_.max_chunk_size) {
    problem(line, index.offset, "metadata larger than " + std::to_string(options_.max_chunk_size));
  } else if (!read_content(index.offset, r, content_) ||
             !decode(content_.data(), content_.size(), out)) {
    problem(line, index.offset, "Metadata record is malformed");
  } else {
    return true;
  }
  error_ = line.front();
  return false;
}

uint64_t McapReader::unreadable_bytes() {
  ensure_scanned();
  return scan_.unreadable;
}

const std::vector<std::string>& McapReader::scan_problems() {
  ensure_scanned();
  return scan_.problems;
}

bool McapReader::for_each_scanned_message(const MessageCallback& callback) {
  return scan(&callback);
}

bool McapReader::for_each_message(const MessageCallback& callback) {
  if (!has_summary_ || summary_chunks_.empty()) return scan(&callback);
  ScanResult definitions;            // Schema and Channel records inside chunks
  std::vector<std::string> ignored;  // check() reports them
  for (const ChunkIndex& index : summary_chunks_) {
    bool stopped = false;
    read_chunk(index.chunk_start_offset, nullptr, &callback, nullptr, definitions, ignored,
               stopped);
    if (stopped) return false;
  }
  return true;
}

bool McapReader::for_each_message_by_log_time(const MessageCallback& callback) {
  std::vector<ChunkIndex> chunks = has_summary_ ? summary_chunks_ : scanned_chunks();
  std::stable_sort(chunks.begin(), chunks.end(), [](const ChunkIndex& a, const ChunkIndex& b) {
    return a.message_start_time < b.message_start_time;
  });
  // A chunk in memory: its records and its messages by log time.
  struct Entry {
    uint64_t log_time;
    uint64_t record_offset;
    std::size_t data_at;
    MessageRef ref;
  };
  struct Loaded {
    Bytes records;
    std::vector<Entry> entries;
  };
  struct Next {
    uint64_t log_time;
    uint64_t chunk_offset;
    uint64_t record_offset;
    std::size_t loaded;
    std::size_t index;
    bool operator>(const Next& o) const {
      if (log_time != o.log_time) return log_time > o.log_time;
      if (chunk_offset != o.chunk_offset) return chunk_offset > o.chunk_offset;
      return record_offset > o.record_offset;
    }
  };
  ScanResult definitions;  // the scan's (no summary) and those inside chunks
  if (!has_summary_) {
    definitions.schemas = scan_.schemas;
    definitions.channels = scan_.channels;
  }
  std::vector<std::string> ignored;  // check() reports them
  std::vector<std::unique_ptr<Loaded>> loaded;
  std::priority_queue<Next, std::vector<Next>, std::greater<Next>> heap;
  std::size_t next_chunk = 0;
  auto load = [&](const ChunkIndex& index) {
    auto chunk = std::make_unique<Loaded>();
    bool stopped = false;
    const MessageCallback collect = [&](const MessageRef& ref) {
      chunk->entries.push_back(Entry{ref.message.log_time, ref.record_offset,
                                     static_cast<std::size_t>(ref.message.data - records_.data()),
                                     ref});
      return true;
    };
    if (!read_chunk(index.chunk_start_offset, nullptr, &collect, nullptr, definitions, ignored,
                    stopped) ||
        chunk->entries.empty()) {
      return;
    }
    chunk->records = std::move(records_);
    records_ = Bytes();
    std::stable_sort(chunk->entries.begin(), chunk->entries.end(),
                     [](const Entry& a, const Entry& b) { return a.log_time < b.log_time; });
    heap.push(Next{chunk->entries[0].log_time, index.chunk_start_offset,
                   chunk->entries[0].record_offset, loaded.size(), 0});
    loaded.push_back(std::move(chunk));
    uint64_t held = content_.capacity() + block_.capacity();
    for (const auto& l : loaded) held += l ? l->records.capacity() : 0;
    peak_buffer_ = std::max(peak_buffer_, held);
  };
  while (next_chunk < chunks.size() || !heap.empty()) {
    // Every chunk that may hold a message as early as the earliest one held.
    while (next_chunk < chunks.size() &&
           (heap.empty() || chunks[next_chunk].message_start_time <= heap.top().log_time)) {
      load(chunks[next_chunk++]);
    }
    if (heap.empty()) continue;
    const Next top = heap.top();
    heap.pop();
    Loaded& chunk = *loaded[top.loaded];
    Entry& entry = chunk.entries[top.index];
    entry.ref.message.data = chunk.records.data() + entry.data_at;
    if (!callback(entry.ref)) return false;
    if (top.index + 1 < chunk.entries.size()) {
      const Entry& following = chunk.entries[top.index + 1];
      heap.push(Next{following.log_time, top.chunk_offset, following.record_offset, top.loaded,
                     top.index + 1});
    } else {
      loaded[top.loaded].reset();  // done with that chunk
    }
  }
  return true;
}

std::vector<RecordedMessage> McapReader::scanned_messages(MessageOrder order) {
  std::vector<RecordedMessage> out;
  for_each_scanned_message(collect_into(out));
  if (order == MessageOrder::kLogTime) sort_by_log_time(out);
  return out;
}

std::vector<RecordedMessage> McapReader::messages(MessageOrder order) {
  std::vector<RecordedMessage> out;
  for_each_message(collect_into(out));
  if (order == MessageOrder::kLogTime) sort_by_log_time(out);
  return out;
}

std::vector<std::string> McapReader::check() {
  ensure_scanned();
  std::vector<std::string> problems = summary_problems_;
  problems.insert(problems.end(), scan_.problems.begin(), scan_.problems.end());
  // Channels and schemas the messages refer to.
  const auto& known_channels = channels();
  const auto& known_schemas = schemas();
  for (const auto& kv : scan_.first_offset) {
    if (!known_channels.count(kv.first)) {
      problem(problems, kv.second, "message on unknown channel " + std::to_string(kv.first));
    }
  }
  for (const auto& kv : known_channels) {
    if (kv.second.schema_id != 0 && !known_schemas.count(kv.second.schema_id)) {
      problem(problems, 0,
              "channel " + std::to_string(kv.first) + " refers to unknown schema " +
                  std::to_string(kv.second.schema_id));
    }
  }
  if (!has_summary_) return problems;
  // The summary's chunk indexes against the chunks found.
  std::map<uint64_t, const ChunkIndex*> by_offset;
  for (const ChunkIndex& c : scan_.chunks) by_offset[c.chunk_start_offset] = &c;
  for (const ChunkIndex& index : summary_chunks_) {
    auto it = by_offset.find(index.chunk_start_offset);
    if (it == by_offset.end()) {
      problem(problems, index.chunk_start_offset, "chunk index points where no chunk starts");
      continue;
    }
    const ChunkIndex& f = *it->second;
    if (f.chunk_length != index.chunk_length || f.compression != index.compression ||
        f.compressed_size != index.compressed_size ||
        f.uncompressed_size != index.uncompressed_size ||
        f.message_start_time != index.message_start_time ||
        f.message_end_time != index.message_end_time) {
      problem(problems, index.chunk_start_offset, "chunk index differs from the chunk");
    }
    if (f.message_index_offsets != index.message_index_offsets ||
        f.message_index_length != index.message_index_length) {
      problem(problems, index.chunk_start_offset,
              "chunk index's message index offsets differ from the Message Index records");
    }
    by_offset.erase(it);
  }
  for (const auto& kv : by_offset) {
    problem(problems, kv.first, "chunk has no chunk index in the summary");
  }
  // Attachment and metadata indexes against the records found.
  std::map<uint64_t, const AttachmentIndex*> attachments;
  for (const AttachmentIndex& a : scan_.attachments) attachments[a.offset] = &a;
  for (const AttachmentIndex& index : summary_attachments_) {
    auto it = attachments.find(index.offset);
    if (it == attachments.end()) {
      problem(problems, index.offset, "attachment index points where no attachment starts");
      continue;
    }
    const AttachmentIndex& f = *it->second;
    if (f.length != index.length || f.log_time != index.log_time ||
        f.create_time != index.create_time || f.data_size != index.data_size ||
        f.name != index.name || f.media_type != index.media_type) {
      problem(problems, index.offset, "attachment index differs from the attachment");
    }
    attachments.erase(it);
  }
  for (const auto& kv : attachments) {
    problem(problems, kv.first, "attachment has no attachment index in the summary");
  }
  std::map<uint64_t, const MetadataIndex*> metadata;
  for (const MetadataIndex& m : scan_.metadata) metadata[m.offset] = &m;
  for (const MetadataIndex& index : summary_metadata_) {
    auto it = metadata.find(index.offset);
    if (it == metadata.end()) {
      problem(problems, index.offset, "metadata index points where no metadata record starts");
      continue;
    }
    if (it->second->length != index.length || it->second->name != index.name) {
      problem(problems, index.offset, "metadata index differs from the metadata record");
    }
    metadata.erase(it);
  }
  for (const auto& kv : metadata) {
    problem(problems, kv.first, "metadata record has no metadata index in the summary");
  }
  if (has_statistics_) {
    if (statistics_.message_count != scan_.message_count ||
        statistics_.channel_message_counts != scan_.counts ||
        statistics_.chunk_count != scan_.chunks.size() ||
        (scan_.message_count > 0 && (statistics_.message_start_time != scan_.first_time ||
                                     statistics_.message_end_time != scan_.last_time))) {
      problem(problems, 0,
              "Statistics (" + std::to_string(statistics_.message_count) +
                  " messages) differ from the data section (" +
                  std::to_string(scan_.message_count) + " messages)");
    }
    if (statistics_.attachment_count != scan_.attachments.size() ||
        statistics_.metadata_count != scan_.metadata.size()) {
      problem(problems, 0,
              "Statistics (" + std::to_string(statistics_.attachment_count) + " attachments, " +
                  std::to_string(statistics_.metadata_count) +
                  " metadata) differ from the data section (" +
                  std::to_string(scan_.attachments.size()) + ", " +
                  std::to_string(scan_.metadata.size()) + ")");
    }
  }
  return problems;
}

}  // namespace mcap
}  // namespace pasillo
