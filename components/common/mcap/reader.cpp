// McapReader: summary first, linear scan for recovery and checks.
#include "components/common/mcap/reader.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>

#include "components/common/mcap/compression.hpp"

namespace pasillo {
namespace mcap {
namespace {

// One record at `pos` of `bytes` (opcode, content), if it is complete.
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
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error_ = path + ": cannot open";
    return false;
  }
  Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    error_ = path + ": read failed";
    return false;
  }
  return open_bytes(std::move(bytes), path, options);
}

bool McapReader::open_bytes(Bytes bytes, const std::string& name, const ReaderOptions& options) {
  *this = McapReader();
  file_ = std::move(bytes);
  return start(name, options);
}

bool McapReader::start(const std::string& name, const ReaderOptions& options) {
  name_ = name;
  options_ = options;
  if (file_.size() < sizeof(kMagic) || !std::equal(kMagic, kMagic + sizeof(kMagic), file_.data())) {
    error_ = name_ + ": offset 0: not an MCAP file (no magic)";
    return false;
  }
  RecordAt r;
  if (!record_at(file_.data(), file_.size(), sizeof(kMagic), r) ||
      r.opcode != static_cast<uint8_t>(Opcode::kHeader) || !decode(r.content, r.size, header_)) {
    error_ = name_ + ": offset 8: no complete Header record";
    return false;
  }
  read_summary();
  return true;
}

void McapReader::read_summary() {
  const uint64_t size = file_.size();
  if (size < 2 * sizeof(kMagic) + kFooterRecordSize) {
    problem(summary_problems_, size, "file too short for Footer and magic (cut?)");
    return;
  }
  const uint8_t* end_magic = file_.data() + size - sizeof(kMagic);
  if (!std::equal(kMagic, kMagic + sizeof(kMagic), end_magic)) {  // cut: scan instead
    problem(summary_problems_, size, "file does not end with Footer and magic (cut?)");
    return;
  }
  const uint64_t footer_pos = size - sizeof(kMagic) - kFooterRecordSize;
  RecordAt r;
  Footer footer;
  if (!record_at(file_.data(), size, footer_pos, r) ||
      r.opcode != static_cast<uint8_t>(Opcode::kFooter) || r.size != 20 ||
      !decode(r.content, r.size, footer)) {
    problem(summary_problems_, footer_pos, "no Footer record before the closing magic");
    return;
  }
  if (footer.summary_start == 0) return;  // a file without summary
  const uint64_t group_end = footer.summary_offset_start ? footer.summary_offset_start : footer_pos;
  if (footer.summary_start < sizeof(kMagic) || footer.summary_start > group_end ||
      group_end > footer_pos) {
    problem(summary_problems_, footer_pos, "Footer's summary offsets point outside the file");
    return;
  }
  if (footer.summary_crc != 0) {
    const uint64_t crc_end = footer_pos + kRecordPrefixSize + 16;
    const uint32_t crc = crc32(file_.data() + footer.summary_start,
                               static_cast<std::size_t>(crc_end - footer.summary_start));
    if (crc != footer.summary_crc) {
      problem(
          summary_problems_, footer.summary_start,
          "summary CRC " + hex32(crc) + " differs from the Footer's " + hex32(footer.summary_crc));
      return;
    }
  }
  for (uint64_t pos = footer.summary_start; pos < group_end; pos += r.total) {
    if (!record_at(file_.data(), group_end, pos, r)) {
      problem(summary_problems_, pos, "summary record runs past the summary");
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
      default: break;  // attachment and metadata indexes: not used here
    }
    if (!ok) {
      problem(summary_problems_, pos,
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

bool McapReader::keep_definition(uint8_t opcode, const uint8_t* content, uint64_t size) {
  if (static_cast<Opcode>(opcode) == Opcode::kSchema) {
    Schema s;
    const bool ok = decode(content, size, s);
    scan_schemas_[s.id] = s;
    return ok;
  }
  Channel c;
  const bool ok = decode(content, size, c);
  scan_channels_[c.id] = c;
  return ok;
}

bool McapReader::read_chunk(uint64_t offset, std::vector<RecordedMessage>* out, ScannedChunk* seen,
                            std::vector<std::string>& problems) {
  RecordAt r;
  ChunkView chunk;
  if (!record_at(file_.data(), file_.size(), offset, r) ||
      r.opcode != static_cast<uint8_t>(Opcode::kChunk)) {
    problem(problems, offset, "no complete Chunk record here");
    return false;
  }
  if (!decode(r.content, r.size, chunk)) {
    problem(problems, offset, "Chunk record is malformed");
    return false;
  }
  if (seen) {
    ChunkIndex& f = seen->found;
    f.message_start_time = chunk.message_start_time;
    f.message_end_time = chunk.message_end_time;
    f.chunk_start_offset = offset;
    f.chunk_length = r.total;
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
  Bytes records;
  std::string why;
  if (!decompress(chunk.compression, chunk.records, chunk.records_size,
                  static_cast<std::size_t>(chunk.uncompressed_size), records, why)) {
    problem(problems, offset, why);
    return false;
  }
  if (chunk.uncompressed_crc != 0) {
    const uint32_t crc = crc32(records.data(), records.size());
    if (crc != chunk.uncompressed_crc) {
      problem(problems, offset,
              "chunk CRC " + hex32(crc) + " differs from the recorded " +
                  hex32(chunk.uncompressed_crc));
      return false;
    }
  }
  for (uint64_t pos = 0; pos < records.size(); pos += r.total) {
    if (!record_at(records.data(), records.size(), pos, r)) {
      problem(problems, offset, "record at " + std::to_string(pos) + " runs past the chunk's end");
      return false;
    }
    bool ok = true;
    switch (static_cast<Opcode>(r.opcode)) {
      case Opcode::kSchema:
      case Opcode::kChannel: ok = keep_definition(r.opcode, r.content, r.size); break;
      case Opcode::kMessage: {
        MessageView m;
        ok = decode(r.content, r.size, m);
        if (!ok) break;
        if (out) {
          out->push_back(RecordedMessage{m.channel_id, m.sequence, m.log_time, m.publish_time,
                                         Bytes(m.data, m.data + m.size), offset, pos});
        }
        if (seen) seen->messages[m.channel_id].emplace_back(pos, m.log_time);
        break;
      }
      default: ok = false;
    }
    if (!ok) {
      problem(problems, offset,
              "record at " + std::to_string(pos) + " in the chunk (opcode " +
                  std::to_string(r.opcode) + ") is malformed or not allowed in a chunk");
      return false;
    }
  }
  if (seen) seen->readable = true;
  return true;
}

void McapReader::scan() {
  if (scanned_) return;
  scanned_ = true;
  const uint64_t size = file_.size();
  RecordAt r;
  uint64_t pos = sizeof(kMagic);
  record_at(file_.data(), size, pos, r);  // the Header, checked in start()
  pos += r.total;
  bool data_end = false;
  while (!data_end && record_at(file_.data(), size, pos, r)) {
    bool ok = true;
    switch (static_cast<Opcode>(r.opcode)) {
      case Opcode::kSchema:
      case Opcode::kChannel: ok = keep_definition(r.opcode, r.content, r.size); break;
      case Opcode::kMessage: {
        MessageView m;
        ok = decode(r.content, r.size, m);
        if (ok) {
          scan_messages_.push_back(RecordedMessage{m.channel_id, m.sequence, m.log_time,
                                                   m.publish_time, Bytes(m.data, m.data + m.size),
                                                   0, pos});
        }
        break;
      }
      case Opcode::kChunk: {
        scan_chunks_.emplace_back();
        read_chunk(pos, &scan_messages_, &scan_chunks_.back(), scan_problems_);
        break;
      }
      case Opcode::kMessageIndex: {
        MessageIndex index;
        ok = decode(r.content, r.size, index);
        if (ok && scan_chunks_.empty()) {
          problem(scan_problems_, pos, "Message Index before any chunk");
        } else if (ok) {
          ScannedChunk& chunk = scan_chunks_.back();
          chunk.found.message_index_offsets[index.channel_id] = pos;
          chunk.found.message_index_length += r.total;
          chunk.indexes[index.channel_id] = index;
        }
        break;
      }
      case Opcode::kDataEnd: {
        uint32_t recorded = 0;
        ok = decode_data_end(r.content, r.size, recorded);
        const uint32_t crc = crc32(file_.data(), static_cast<std::size_t>(pos));
        if (ok && recorded != 0 && crc != recorded) {
          problem(scan_problems_, pos,
                  "data section CRC " + hex32(crc) + " differs from Data End's " + hex32(recorded));
        }
        data_end = true;
        break;
      }
      case Opcode::kFooter: data_end = true; break;  // a file written without Data End
      case Opcode::kHeader: ok = false; break;
      default: break;  // attachments, metadata: skipped
    }
    if (!ok) {
      problem(scan_problems_, pos,
              "record with opcode " + std::to_string(r.opcode) + " is malformed; scan stops");
      break;
    }
    pos += r.total;
  }
  if (!data_end) {
    unreadable_ = size - pos;
    problem(scan_problems_, pos,
            "data section ends without Data End (cut file?): " + std::to_string(unreadable_) +
                " bytes unreadable");
  }
}

const std::map<uint16_t, Schema>& McapReader::schemas() {
  if (has_summary_) return summary_schemas_;
  scan();
  return scan_schemas_;
}

const std::map<uint16_t, Channel>& McapReader::channels() {
  if (has_summary_) return summary_channels_;
  scan();
  return scan_channels_;
}

uint64_t McapReader::unreadable_bytes() {
  scan();
  return unreadable_;
}

std::vector<RecordedMessage> McapReader::scanned_messages(MessageOrder order) {
  scan();
  std::vector<RecordedMessage> out = scan_messages_;
  if (order == MessageOrder::kLogTime) sort_by_log_time(out);
  return out;
}

std::vector<RecordedMessage> McapReader::messages(MessageOrder order) {
  if (!has_summary_ || summary_chunks_.empty()) return scanned_messages(order);
  std::vector<RecordedMessage> out;
  std::vector<std::string> ignored;  // check() reports them
  for (const ChunkIndex& index : summary_chunks_) {
    read_chunk(index.chunk_start_offset, &out, nullptr, ignored);
  }
  if (order == MessageOrder::kLogTime) sort_by_log_time(out);
  return out;
}

std::vector<std::string> McapReader::check() {
  scan();
  std::vector<std::string> problems = summary_problems_;
  problems.insert(problems.end(), scan_problems_.begin(), scan_problems_.end());
  // Every message indexed, every index entry at a message of its channel and time.
  for (const ScannedChunk& chunk : scan_chunks_) {
    if (!chunk.readable) continue;
    const uint64_t at = chunk.found.chunk_start_offset;
    for (const auto& kv : chunk.messages) {
      std::set<std::pair<uint64_t, uint64_t>> in_chunk(kv.second.begin(), kv.second.end());
      std::set<std::pair<uint64_t, uint64_t>> indexed;
      auto index = chunk.indexes.find(kv.first);
      if (index != chunk.indexes.end()) {
        for (const auto& e : index->second.entries) indexed.emplace(e.second, e.first);
      }
      if (indexed != in_chunk) {
        problem(problems, at,
                "channel " + std::to_string(kv.first) + ": " + std::to_string(in_chunk.size()) +
                    " messages in the chunk, the Message Index lists " +
                    std::to_string(indexed.size()) + " other or different ones");
      }
    }
    for (const auto& kv : chunk.indexes) {
      if (!chunk.messages.count(kv.first) && !kv.second.entries.empty()) {
        problem(problems, at,
                "Message Index for channel " + std::to_string(kv.first) +
                    " lists messages the chunk does not have");
      }
    }
  }
  // Channels and schemas the messages refer to.
  const auto& known_channels = channels();
  const auto& known_schemas = schemas();
  std::set<uint16_t> reported;
  for (const RecordedMessage& m : scan_messages_) {
    if (!known_channels.count(m.channel_id) && reported.insert(m.channel_id).second) {
      problem(problems, m.chunk_offset ? m.chunk_offset : m.record_offset,
              "message on unknown channel " + std::to_string(m.channel_id));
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
  std::map<uint64_t, const ScannedChunk*> by_offset;
  for (const ScannedChunk& c : scan_chunks_) by_offset[c.found.chunk_start_offset] = &c;
  for (const ChunkIndex& index : summary_chunks_) {
    auto it = by_offset.find(index.chunk_start_offset);
    if (it == by_offset.end()) {
      problem(problems, index.chunk_start_offset, "chunk index points where no chunk starts");
      continue;
    }
    const ChunkIndex& f = it->second->found;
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
  if (has_statistics_) {
    std::map<uint16_t, uint64_t> counts;
    uint64_t first = 0;
    uint64_t last = 0;
    for (const RecordedMessage& m : scan_messages_) {
      if (counts.empty() || m.log_time < first) first = m.log_time;
      if (counts.empty() || m.log_time > last) last = m.log_time;
      ++counts[m.channel_id];
    }
    if (statistics_.message_count != scan_messages_.size() ||
        statistics_.channel_message_counts != counts ||
        statistics_.chunk_count != scan_chunks_.size() ||
        (!counts.empty() &&
         (statistics_.message_start_time != first || statistics_.message_end_time != last))) {
      problem(problems, 0,
              "Statistics (" + std::to_string(statistics_.message_count) +
                  " messages) differ from the data section (" +
                  std::to_string(scan_messages_.size()) + " messages)");
    }
  }
  return problems;
}

}  // namespace mcap
}  // namespace pasillo
