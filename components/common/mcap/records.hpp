// MCAP records (https://mcap.dev/spec, major version 0): the structs, their
// little-endian encoding into whole records (opcode, u64 content length,
// content) and their decoding from a record's content. No I/O, no DDS.
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_RECORDS_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_RECORDS_HPP

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pasillo {
namespace mcap {

using Bytes = std::vector<uint8_t>;
using StringMap = std::map<std::string, std::string>;

/// The eight bytes at both ends of every file: 0x89 "MCAP" '0' "\r\n".
constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
/// Opcode byte plus the u64 content length in front of every record.
constexpr std::size_t kRecordPrefixSize = 9;
/// A Footer record's whole size (prefix plus 8 + 8 + 4 bytes of content).
constexpr std::size_t kFooterRecordSize = kRecordPrefixSize + 20;

enum class Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

struct Header {
  std::string profile;
  std::string library;
};

struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;
  Bytes data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  StringMap metadata;
};

/// A Message record; `data` points into the buffer it was decoded from (or the
/// caller's bytes when writing): no copy is made.
struct MessageView {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;      ///< [ns]
  uint64_t publish_time = 0;  ///< [ns]
  const uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// A Chunk record; `records` points into the buffer it was decoded from.
struct ChunkView {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;  ///< "", "zstd" or "lz4"
  const uint8_t* records = nullptr;
  std::size_t records_size = 0;
};

struct MessageIndex {
  uint16_t channel_id = 0;
  /// (log_time, offset of the Message record in the uncompressed chunk records)
  std::vector<std::pair<uint64_t, uint64_t>> entries;
};

struct ChunkIndex {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;                     ///< file offset of the Chunk record's opcode
  uint64_t chunk_length = 0;                           ///< whole Chunk record, prefix included
  std::map<uint16_t, uint64_t> message_index_offsets;  ///< channel -> file offset
  uint64_t message_index_length = 0;  ///< all Message Index records after the chunk
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

/// An Attachment record (outside chunks): a file stored in the recording, such
/// as a component's configuration. `data` points into the buffer it was decoded
/// from (or the caller's bytes when writing); `crc` covers every field before it.
struct AttachmentView {
  uint64_t log_time = 0;     ///< [ns]
  uint64_t create_time = 0;  ///< [ns]
  std::string name;
  std::string media_type;
  const uint8_t* data = nullptr;
  std::size_t size = 0;
  uint32_t crc = 0;
};

/// The summary's pointer to an Attachment record.
struct AttachmentIndex {
  uint64_t offset = 0;  ///< file offset of the Attachment record's opcode
  uint64_t length = 0;  ///< whole record, prefix included
  uint64_t log_time = 0;
  uint64_t create_time = 0;
  uint64_t data_size = 0;
  std::string name;
  std::string media_type;
};

/// A Metadata record (outside chunks): a named string map.
struct Metadata {
  std::string name;
  StringMap metadata;
};

/// The summary's pointer to a Metadata record.
struct MetadataIndex {
  uint64_t offset = 0;  ///< file offset of the Metadata record's opcode
  uint64_t length = 0;  ///< whole record, prefix included
  std::string name;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

struct Footer {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

/// zlib's CRC-32 of `size` bytes, continuing from `crc` (0 to start).
uint32_t crc32(const uint8_t* data, std::size_t size, uint32_t crc = 0);

/// Appends one whole record (opcode, length, content) to `out`.
void append_record(Bytes& out, const Header& record);
void append_record(Bytes& out, const Schema& record);
void append_record(Bytes& out, const Channel& record);
void append_record(Bytes& out, const MessageView& record);
void append_record(Bytes& out, const ChunkView& record);
void append_record(Bytes& out, const MessageIndex& record);
void append_record(Bytes& out, const ChunkIndex& record);
void append_record(Bytes& out, const Statistics& record);
void append_record(Bytes& out, const SummaryOffset& record);
/// Fills in the record's CRC (the `crc` given is ignored).
void append_record(Bytes& out, const AttachmentView& record);
void append_record(Bytes& out, const AttachmentIndex& record);
void append_record(Bytes& out, const Metadata& record);
void append_record(Bytes& out, const MetadataIndex& record);
void append_record(Bytes& out, const Footer& record);
void append_data_end(Bytes& out, uint32_t data_section_crc);

/// Decodes a record's content (what follows the 9-byte prefix); false when the
/// content is too short or a length inside it runs past its end.
bool decode(const uint8_t* content, std::size_t size, Header& record);
bool decode(const uint8_t* content, std::size_t size, Schema& record);
bool decode(const uint8_t* content, std::size_t size, Channel& record);
bool decode(const uint8_t* content, std::size_t size, MessageView& record);
bool decode(const uint8_t* content, std::size_t size, ChunkView& record);
bool decode(const uint8_t* content, std::size_t size, MessageIndex& record);
bool decode(const uint8_t* content, std::size_t size, ChunkIndex& record);
bool decode(const uint8_t* content, std::size_t size, Statistics& record);
bool decode(const uint8_t* content, std::size_t size, SummaryOffset& record);
bool decode(const uint8_t* content, std::size_t size, AttachmentView& record);
bool decode(const uint8_t* content, std::size_t size, AttachmentIndex& record);
bool decode(const uint8_t* content, std::size_t size, Metadata& record);
bool decode(const uint8_t* content, std::size_t size, MetadataIndex& record);
/// The CRC an Attachment record's content must carry: of every field before the CRC.
uint32_t attachment_crc(const uint8_t* content, std::size_t size);
bool decode(const uint8_t* content, std::size_t size, Footer& record);
bool decode_data_end(const uint8_t* content, std::size_t size, uint32_t& data_section_crc);

/// Little-endian u64 at `p` (bytes by shifts).
uint64_t load_u64(const uint8_t* p);

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_RECORDS_HPP
