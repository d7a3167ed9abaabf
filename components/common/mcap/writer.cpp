// McapWriter: the data section as it goes, the summary at close.
#include "components/common/mcap/writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace pasillo {
namespace mcap {

McapWriter::~McapWriter() {
  if (file_) close();
}

bool McapWriter::fail(const std::string& what) {
  error_ = path_ + ": " + what;
  return false;
}

bool McapWriter::open(const std::string& path, const WriterOptions& options) {
  if (file_) return fail("already open");
  reset();  // nothing of a previous file (schemas, channels, indexes, chunk) carries over
  path_ = path;
  options_ = options;
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (options.overwrite ? O_TRUNC : O_EXCL);
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) return fail(std::string("cannot create: ") + std::strerror(errno));
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    return fail(std::string("cannot open: ") + std::strerror(errno));
  }
  // The chunk's buffers at their largest from the start (resident: written once), so that a
  // long recording's memory is flat from its first second on.
  const std::size_t largest =
      std::min<std::size_t>(options.chunk_size, std::size_t{8} << 20) + (64u << 10);
  for (Bytes* buffer : {&chunk_, &compressed_, &scratch_}) {
    buffer->resize(largest + largest / 64 + (64u << 10));
    buffer->clear();
  }
  Bytes start(kMagic, kMagic + sizeof(kMagic));
  append_record(start, Header{options.profile, options.library});
  return put(start);
}

void McapWriter::reset() {
  error_.clear();
  offset_ = 0;
  data_crc_ = 0;
  schemas_.clear();
  channels_.clear();
  stats_ = Statistics();
  chunk_indexes_.clear();
  attachment_indexes_.clear();
  metadata_indexes_.clear();
  chunk_.clear();
  chunk_start_time_ = 0;
  chunk_end_time_ = 0;
  chunk_index_.clear();
}

bool McapWriter::put(const Bytes& bytes) {
  if (bytes.empty()) return true;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    return fail(std::string("write failed: ") + std::strerror(errno));
  }
  data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
  return true;
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                const std::string& text) {
  if (!file_) {
    fail("not open");
    return 0;
  }
  if (schemas_.size() >= 0xFFFF) {
    fail("more than 65535 schemas");
    return 0;
  }
  Schema schema;
  schema.id = static_cast<uint16_t>(schemas_.size() + 1);
  schema.name = name;
  schema.encoding = encoding;
  schema.data.assign(text.begin(), text.end());
  scratch_.clear();
  append_record(scratch_, schema);
  if (!put(scratch_)) return 0;
  schemas_.push_back(schema);
  stats_.schema_count = static_cast<uint16_t>(schemas_.size());
  return schema.id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic,
                                 const std::string& message_encoding, const StringMap& metadata) {
  if (!file_) {
    fail("not open");
    return 0;
  }
  if (channels_.size() >= 0xFFFF) {
    fail("more than 65535 channels");
    return 0;
  }
  Channel channel;
  channel.id = static_cast<uint16_t>(channels_.size() + 1);
  channel.schema_id = schema_id;
  channel.topic = topic;
  channel.message_encoding = message_encoding;
  channel.metadata = metadata;
  scratch_.clear();
  append_record(scratch_, channel);
  if (!put(scratch_)) return 0;
  channels_.push_back(channel);
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
  return channel.id;
}

bool McapWriter::add_attachment(const std::string& name, const std::string& media_type,
                                uint64_t log_time_ns, uint64_t create_time_ns, const Bytes& data) {
  if (!file_) return fail("not open");
  AttachmentView attachment;
  attachment.log_time = log_time_ns;
  attachment.create_time = create_time_ns;
  attachment.name = name;
  attachment.media_type = media_type;
  attachment.data = data.data();
  attachment.size = data.size();
  scratch_.clear();
  append_record(scratch_, attachment);
  AttachmentIndex index{offset_, scratch_.size(), log_time_ns, create_time_ns, data.size(),
                        name,    media_type};
  if (!put(scratch_)) return false;
  attachment_indexes_.push_back(index);
  stats_.attachment_count = static_cast<uint32_t>(attachment_indexes_.size());
  return true;
}

bool McapWriter::add_metadata(const std::string& name, const StringMap& metadata) {
  if (!file_) return fail("not open");
  scratch_.clear();
  append_record(scratch_, Metadata{name, metadata});
  MetadataIndex index{offset_, scratch_.size(), name};
  if (!put(scratch_)) return false;
  metadata_indexes_.push_back(index);
  stats_.metadata_count = static_cast<uint32_t>(metadata_indexes_.size());
  return true;
}

bool McapWriter::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                       uint64_t publish_time_ns, const uint8_t* data, std::size_t size) {
  if (!file_) return fail("not open");
  if (channel_id == 0 || channel_id > channels_.size()) return fail("unknown channel id");
  if (chunk_.empty() || log_time_ns < chunk_start_time_) chunk_start_time_ = log_time_ns;
  if (chunk_.empty() || log_time_ns > chunk_end_time_) chunk_end_time_ = log_time_ns;
  MessageIndex& index = chunk_index_[channel_id];
  index.channel_id = channel_id;
  index.entries.emplace_back(log_time_ns, chunk_.size());
  append_record(chunk_,
                MessageView{channel_id, sequence, log_time_ns, publish_time_ns, data, size});
  if (stats_.message_count == 0 || log_time_ns < stats_.message_start_time) {
    stats_.message_start_time = log_time_ns;
  }
  if (stats_.message_count == 0 || log_time_ns > stats_.message_end_time) {
    stats_.message_end_time = log_time_ns;
  }
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= options_.chunk_size) return end_chunk();
  return true;
}

bool McapWriter::end_chunk() {
  if (chunk_.empty()) return true;
  ChunkView chunk;
  chunk.message_start_time = chunk_start_time_;
  chunk.message_end_time = chunk_end_time_;
  chunk.uncompressed_size = chunk_.size();
  chunk.uncompressed_crc = crc32(chunk_.data(), chunk_.size());
  chunk.compression = compression_name(options_.compression);
  std::string why;
  if (!compress(options_.compression, chunk_.data(), chunk_.size(), compressed_, why)) {
    return fail(why);
  }
  chunk.records = compressed_.data();
  chunk.records_size = compressed_.size();

  ChunkIndex entry;
  entry.message_start_time = chunk_start_time_;
  entry.message_end_time = chunk_end_time_;
  entry.chunk_start_offset = offset_;
  entry.compression = chunk.compression;
  entry.compressed_size = compressed_.size();
  entry.uncompressed_size = chunk_.size();
  scratch_.clear();
  append_record(scratch_, chunk);
  entry.chunk_length = scratch_.size();
  // The Message Index records follow the chunk, one per channel, by log time.
  for (auto& kv : chunk_index_) {
    entry.message_index_offsets[kv.first] = entry.chunk_start_offset + scratch_.size();
    std::stable_sort(kv.second.entries.begin(), kv.second.entries.end(),
                     [](const std::pair<uint64_t, uint64_t>& a,
                        const std::pair<uint64_t, uint64_t>& b) { return a.first < b.first; });
    append_record(scratch_, kv.second);
  }
  entry.message_index_length = scratch_.size() - entry.chunk_length;
  if (!put(scratch_)) return false;
  chunk_indexes_.push_back(entry);
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
  return true;
}

bool McapWriter::flush(bool sync) {
  if (!file_) return fail("not open");
  if (!end_chunk()) return false;
  if (std::fflush(file_) != 0) return fail(std::string("flush failed: ") + std::strerror(errno));
  if (sync && ::fsync(::fileno(file_)) != 0) {
    return fail(std::string("fsync failed: ") + std::strerror(errno));
  }
  return true;
}

bool McapWriter::close() {
  if (!file_) return fail("not open");
  bool ok = end_chunk();
  Bytes tail;
  if (ok) {
    append_data_end(tail, data_crc_);
    const uint64_t summary_start = offset_ + tail.size();
    // The summary: one group per record kind, then an offset record per group.
    std::vector<SummaryOffset> groups;
    auto group = [&](Opcode opcode, auto append_all) {
      const std::size_t start = tail.size();
      append_all();
      if (tail.size() == start) return;
      groups.push_back(
          SummaryOffset{static_cast<uint8_t>(opcode), offset_ + start, tail.size() - start});
    };
    group(Opcode::kSchema, [&] {
      for (const Schema& s : schemas_) append_record(tail, s);
    });
    group(Opcode::kChannel, [&] {
      for (const Channel& c : channels_) append_record(tail, c);
    });
    group(Opcode::kStatistics, [&] { append_record(tail, stats_); });
    group(Opcode::kChunkIndex, [&] {
      for (const ChunkIndex& c : chunk_indexes_) append_record(tail, c);
    });
    group(Opcode::kAttachmentIndex, [&] {
      for (const AttachmentIndex& a : attachment_indexes_) append_record(tail, a);
    });
    group(Opcode::kMetadataIndex, [&] {
      for (const MetadataIndex& m : metadata_indexes_) append_record(tail, m);
    });
    const uint64_t summary_offset_start = offset_ + tail.size();
    for (const SummaryOffset& g : groups) append_record(tail, g);
    Footer footer{summary_start, summary_offset_start, 0};
    append_record(tail, footer);
    // The summary CRC covers the summary start up to the footer's CRC field.
    const std::size_t crc_from = static_cast<std::size_t>(summary_start - offset_);
    const std::size_t crc_to = tail.size() - 4;
    const uint32_t crc = crc32(tail.data() + crc_from, crc_to - crc_from);
    for (int i = 0; i < 4; ++i)
      tail[crc_to + static_cast<std::size_t>(i)] = (crc >> (8 * i)) & 0xFFu;
    tail.insert(tail.end(), kMagic, kMagic + sizeof(kMagic));
    ok = put(tail);
  }
  if (std::fclose(file_) != 0 && ok)
    ok = fail(std::string("close failed: ") + std::strerror(errno));
  file_ = nullptr;
  return ok;
}

}  // namespace mcap
}  // namespace pasillo
