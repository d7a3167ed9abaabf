// MCAP record encoding and decoding: little-endian integers, u32-length strings,
// byte arrays and maps, u64 record lengths (https://mcap.dev/spec).
#include "components/common/mcap/records.hpp"

#include <zlib.h>

#include <limits>

namespace pasillo {
namespace mcap {
namespace {

// Appends fields to a record's content.
class FieldWriter {
 public:
  explicit FieldWriter(Bytes& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { unsigned_le(v, 2); }
  void u32(uint32_t v) { unsigned_le(v, 4); }
  void u64(uint64_t v) { unsigned_le(v, 8); }
  void raw(const uint8_t* data, std::size_t size) {
    if (size > 0) out_.insert(out_.end(), data, data + size);
  }
  void string(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    raw(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  }
  // A u32 byte length, then what `body` appends.
  template <typename Body>
  void length32(Body body) {
    const std::size_t at = out_.size();
    u32(0);
    body();
    patch(at, out_.size() - at - 4, 4);
  }
  std::size_t size() const { return out_.size(); }
  void patch(std::size_t at, uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_[at + static_cast<std::size_t>(i)] = byte(v, i);
  }

 private:
  static uint8_t byte(uint64_t v, int i) { return static_cast<uint8_t>((v >> (8 * i)) & 0xFFu); }
  void unsigned_le(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(byte(v, i));
  }
  Bytes& out_;
};

// Opcode, u64 length patched after `body` has appended the content.
template <typename Body>
void record(Bytes& out, Opcode opcode, Body body) {
  FieldWriter w(out);
  w.u8(static_cast<uint8_t>(opcode));
  const std::size_t at = w.size();
  w.u64(0);
  body(w);
  w.patch(at, w.size() - at - 8, 8);
}

// Reads fields from a record's content; every read past the end fails and
// leaves `ok()` false for good.
class FieldReader {
 public:
  FieldReader(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool ok() const { return ok_; }
  std::size_t remaining() const { return size_ - pos_; }
  uint8_t u8() { return static_cast<uint8_t>(unsigned_le(1)); }
  uint16_t u16() { return static_cast<uint16_t>(unsigned_le(2)); }
  uint32_t u32() { return static_cast<uint32_t>(unsigned_le(4)); }
  uint64_t u64() { return unsigned_le(8); }
  const uint8_t* take(uint64_t n) {
    if (!ok_ || n > remaining()) {
      ok_ = false;
      return nullptr;
    }
    const uint8_t* p = data_ + pos_;
    pos_ += static_cast<std::size_t>(n);
    return p;
  }
  std::string string() {
    const uint32_t n = u32();
    const uint8_t* p = take(n);
    return p ? std::string(reinterpret_cast<const char*>(p), n) : std::string();
  }
  // A reader over the next u32-length-prefixed span.
  FieldReader sub32() {
    const uint32_t n = u32();
    const uint8_t* p = take(n);
    FieldReader sub(p, p ? n : 0);
    sub.ok_ = p != nullptr;
    return sub;
  }

 private:
  uint64_t unsigned_le(int bytes) {
    const uint8_t* p = take(static_cast<uint64_t>(bytes));
    if (!p) return 0;
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(p[i] & 0xFFu) << (8 * i);
    return v;
  }
  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace

uint64_t load_u64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i] & 0xFFu) << (8 * i);
  return v;
}

uint32_t crc32(const uint8_t* data, std::size_t size, uint32_t crc) {
  uLong c = crc;
  while (size > 0) {
    const uInt n = size > std::numeric_limits<uInt>::max() ? std::numeric_limits<uInt>::max()
                                                           : static_cast<uInt>(size);
    c = ::crc32(c, data, n);
    data += n;
    size -= n;
  }
  return static_cast<uint32_t>(c);
}

void append_record(Bytes& out, const Header& r) {
  record(out, Opcode::kHeader, [&](FieldWriter& w) {
    w.string(r.profile);
    w.string(r.library);
  });
}

void append_record(Bytes& out, const Schema& r) {
  record(out, Opcode::kSchema, [&](FieldWriter& w) {
    w.u16(r.id);
    w.string(r.name);
    w.string(r.encoding);
    w.u32(static_cast<uint32_t>(r.data.size()));
    w.raw(r.data.data(), r.data.size());
  });
}

void append_record(Bytes& out, const Channel& r) {
  record(out, Opcode::kChannel, [&](FieldWriter& w) {
    w.u16(r.id);
    w.u16(r.schema_id);
    w.string(r.topic);
    w.string(r.message_encoding);
    w.length32([&] {
      for (const auto& kv : r.metadata) {
        w.string(kv.first);
        w.string(kv.second);
      }
    });
  });
}

void append_record(Bytes& out, const MessageView& r) {
  record(out, Opcode::kMessage, [&](FieldWriter& w) {
    w.u16(r.channel_id);
    w.u32(r.sequence);
    w.u64(r.log_time);
    w.u64(r.publish_time);
    w.raw(r.data, r.size);
  });
}

void append_record(Bytes& out, const ChunkView& r) {
  record(out, Opcode::kChunk, [&](FieldWriter& w) {
    w.u64(r.message_start_time);
    w.u64(r.message_end_time);
    w.u64(r.uncompressed_size);
    w.u32(r.uncompressed_crc);
    w.string(r.compression);
    w.u64(r.records_size);
    w.raw(r.records, r.records_size);
  });
}

void append_record(Bytes& out, const MessageIndex& r) {
  record(out, Opcode::kMessageIndex, [&](FieldWriter& w) {
    w.u16(r.channel_id);
    w.length32([&] {
      for (const auto& e : r.entries) {
        w.u64(e.first);
        w.u64(e.second);
      }
    });
  });
}

void append_record(Bytes& out, const ChunkIndex& r) {
  record(out, Opcode::kChunkIndex, [&](FieldWriter& w) {
    w.u64(r.message_start_time);
    w.u64(r.message_end_time);
    w.u64(r.chunk_start_offset);
    w.u64(r.chunk_length);
    w.length32([&] {
      for (const auto& kv : r.message_index_offsets) {
        w.u16(kv.first);
        w.u64(kv.second);
      }
    });
    w.u64(r.message_index_length);
    w.string(r.compression);
    w.u64(r.compressed_size);
    w.u64(r.uncompressed_size);
  });
}

void append_record(Bytes& out, const Statistics& r) {
  record(out, Opcode::kStatistics, [&](FieldWriter& w) {
    w.u64(r.message_count);
    w.u16(r.schema_count);
    w.u32(r.channel_count);
    w.u32(r.attachment_count);
    w.u32(r.metadata_count);
    w.u32(r.chunk_count);
    w.u64(r.message_start_time);
    w.u64(r.message_end_time);
    w.length32([&] {
      for (const auto& kv : r.channel_message_counts) {
        w.u16(kv.first);
        w.u64(kv.second);
      }
    });
  });
}

void append_record(Bytes& out, const SummaryOffset& r) {
  record(out, Opcode::kSummaryOffset, [&](FieldWriter& w) {
    w.u8(r.group_opcode);
    w.u64(r.group_start);
    w.u64(r.group_length);
  });
}

void append_record(Bytes& out, const Footer& r) {
  record(out, Opcode::kFooter, [&](FieldWriter& w) {
    w.u64(r.summary_start);
    w.u64(r.summary_offset_start);
    w.u32(r.summary_crc);
  });
}

void append_record(Bytes& out, const AttachmentView& r) {
  const std::size_t start = out.size();
  record(out, Opcode::kAttachment, [&](FieldWriter& w) {
    w.u64(r.log_time);
    w.u64(r.create_time);
    w.string(r.name);
    w.string(r.media_type);
    w.u64(r.size);
    w.raw(r.data, r.size);
    const std::size_t content = start + kRecordPrefixSize;
    w.u32(crc32(out.data() + content, out.size() - content));
  });
}

void append_record(Bytes& out, const AttachmentIndex& r) {
  record(out, Opcode::kAttachmentIndex, [&](FieldWriter& w) {
    w.u64(r.offset);
    w.u64(r.length);
    w.u64(r.log_time);
    w.u64(r.create_time);
    w.u64(r.data_size);
    w.string(r.name);
    w.string(r.media_type);
  });
}

void append_record(Bytes& out, const Metadata& r) {
  record(out, Opcode::kMetadata, [&](FieldWriter& w) {
    w.string(r.name);
    w.length32([&] {
      for (const auto& kv : r.metadata) {
        w.string(kv.first);
        w.string(kv.second);
      }
    });
  });
}

void append_record(Bytes& out, const MetadataIndex& r) {
  record(out, Opcode::kMetadataIndex, [&](FieldWriter& w) {
    w.u64(r.offset);
    w.u64(r.length);
    w.string(r.name);
  });
}

void append_data_end(Bytes& out, uint32_t data_section_crc) {
  record(out, Opcode::kDataEnd, [&](FieldWriter& w) { w.u32(data_section_crc); });
}

bool decode(const uint8_t* content, std::size_t size, Header& r) {
  FieldReader f(content, size);
  r.profile = f.string();
  r.library = f.string();
  return f.ok();
}

bool decode(const uint8_t* content, std::size_t size, Schema& r) {
  FieldReader f(content, size);
  r.id = f.u16();
  r.name = f.string();
  r.encoding = f.string();
  const uint32_t n = f.u32();
  const uint8_t* p = f.take(n);
  if (p) r.data.assign(p, p + n);
  return f.ok();
}

bool decode(const uint8_t* content, std::size_t size, Channel& r) {
  FieldReader f(content, size);
  r.id = f.u16();
  r.schema_id = f.u16();
  r.topic = f.string();
  r.message_encoding = f.string();
  FieldReader map = f.sub32();
  r.metadata.clear();
  while (map.ok() && map.remaining() > 0) {
    std::string key = map.string();
    std::string value = map.string();
    if (map.ok()) r.metadata[key] = value;
  }
  return f.ok() && map.ok();
}

bool decode(const uint8_t* content, std::size_t size, MessageView& r) {
  FieldReader f(content, size);
  r.channel_id = f.u16();
  r.sequence = f.u32();
  r.log_time = f.u64();
  r.publish_time = f.u64();
  r.size = f.remaining();
  r.data = f.take(r.size);
  return f.ok();
}

bool decode(const uint8_t* content, std::size_t size, ChunkView& r) {
  FieldReader f(content, size);
  r.message_start_time = f.u64();
  r.message_end_time = f.u64();
  r.uncompressed_size = f.u64();
  r.uncompressed_crc = f.u32();
  r.compression = f.string();
  const uint64_t n = f.u64();
  r.records = f.take(n);
  r.records_size = r.records ? static_cast<std::size_t>(n) : 0;
  return f.ok();
}

bool decode(const uint8_t* content, std::size_t size, MessageIndex& r) {
  FieldReader f(content, size);
  r.channel_id = f.u16();
  FieldReader array = f.sub32();
  r.entries.clear();
  while (array.ok() && array.remaining() > 0) {
    const uint64_t time = array.u64();
    const uint64_t offset = array.u64();
    if (array.ok()) r.entries.emplace_back(time, offset);
  }
  return f.ok() && array.ok();
}

bool decode(const uint8_t* content, std::size_t size, ChunkIndex& r) {
  FieldReader f(content, size);
  r.message_start_time = f.u64();
  r.message_end_time = f.u64();
  r.chunk_start_offset = f.u64();
  r.chunk_length = f.u64();
  FieldReader map = f.sub32();
  r.message_index_offsets.clear();
  while (map.ok() && map.remaining() > 0) {
    const uint16_t channel = map.u16();
    const uint64_t offset = map.u64();
    if (map.ok()) r.message_index_offsets[channel] = offset;
  }
  r.message_index_length = f.u64();
  r.compression = f.string();
  r.compressed_size = f.u64();
  r.uncompressed_size = f.u64();
  return f.ok() && map.ok();
}

bool decode(const uint8_t* content, std::size_t size, Statistics& r) {
  FieldReader f(content, size);
  r.message_count = f.u64();
  r.schema_count = f.u16();
  r.channel_count = f.u32();
  r.attachment_count = f.u32();
  r.metadata_count = f.u32();
  r.chunk_count = f.u32();
  r.message_start_time = f.u64();
  r.message_end_time = f.u64();
  FieldReader map = f.sub32();
  r.channel_message_counts.clear();
  while (map.ok() && map.remaining() > 0) {
    const uint16_t channel = map.u16();
    const uint64_t count = map.u64();
    if (map.ok()) r.channel_message_counts[channel] = count;
  }
  return f.ok() && map.ok();
}

bool decode(const uint8_t* content, std::size_t size, SummaryOffset& r) {
  FieldReader f(content, size);
  r.group_opcode = f.u8();
  r.group_start = f.u64();
  r.group_length = f.u64();
  return f.ok();
}

bool decode(const uint8_t* content, std::size_t size, Footer& r) {
  FieldReader f(content, size);
  r.summary_start = f.u64();
  r.summary_offset_start = f.u64();
  r.summary_crc = f.u32();
  return f.ok();
}

bool decode(const uint8_t* content, std::size_t size, AttachmentView& r) {
  FieldReader f(content, size);
  r.log_time = f.u64();
  r.create_time = f.u64();
  r.name = f.string();
  r.media_type = f.string();
  const uint64_t n = f.u64();
  r.data = f.take(n);
  r.size = r.data ? static_cast<std::size_t>(n) : 0;
  r.crc = f.u32();
  return f.ok();
}

uint32_t attachment_crc(const uint8_t* content, std::size_t size) {
  return size < 4 ? 0 : crc32(content, size - 4);
}

bool decode(const uint8_t* content, std::size_t size, AttachmentIndex& r) {
  FieldReader f(content, size);
  r.offset = f.u64();
  r.length = f.u64();
  r.log_time = f.u64();
  r.create_time = f.u64();
  r.data_size = f.u64();
  r.name = f.string();
  r.media_type = f.string();
  return f.ok();
}

bool decode(const uint8_t* content, std::size_t size, Metadata& r) {
  FieldReader f(content, size);
  r.name = f.string();
  FieldReader map = f.sub32();
  r.metadata.clear();
  while (map.ok() && map.remaining() > 0) {
    std::string key = map.string();
    std::string value = map.string();
    if (map.ok()) r.metadata[key] = value;
  }
  return f.ok() && map.ok();
}

bool decode(const uint8_t* content, std::size_t size, MetadataIndex& r) {
  FieldReader f(content, size);
  r.offset = f.u64();
  r.length = f.u64();
  r.name = f.string();
  return f.ok();
}

bool decode_data_end(const uint8_t* content, std::size_t size, uint32_t& data_section_crc) {
  FieldReader f(content, size);
  data_section_crc = f.u32();
  return f.ok();
}

}  // namespace mcap
}  // namespace pasillo
