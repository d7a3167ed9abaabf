// McapReader: reads an MCAP file (https://mcap.dev/spec) without holding it in
// memory: the summary from the end of the file when the footer points at one
// (schemas, channels, statistics, chunk, attachment and metadata indexes), then
// chunk by chunk through the chunk indexes; otherwise, and for recovery and
// checking, a linear scan of the data section, one record (one chunk) at a
// time, that stops at the last complete record of a cut file and says how many
// bytes it could not read. Memory is bounded by the largest chunk (compressed
// plus uncompressed) and the summary. Decompresses chunks (zstd, lz4, none),
// gives messages in file or log-time order, reads attachments and metadata, and
// check() verifies CRCs and index consistency. Every problem is one line:
// "FILE: offset N: what".
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_READER_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_READER_HPP

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "components/common/mcap/records.hpp"
#include "components/common/mcap/source.hpp"

namespace pasillo {
namespace mcap {

/// One message as read, owning its bytes.
struct RecordedMessage {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;      ///< [ns]
  uint64_t publish_time = 0;  ///< [ns]
  Bytes data;
  uint64_t chunk_offset = 0;   ///< file offset of its Chunk record (0: outside chunks)
  uint64_t record_offset = 0;  ///< offset of its record in the chunk's records (or the file)
};

/// One message as the streaming reader hands it over: `message.data` points into
/// the reader's chunk buffer and is valid only during the callback.
struct MessageRef {
  MessageView message;
  const Channel* channel = nullptr;  ///< null: a channel the file never defined
  const Schema* schema = nullptr;    ///< null: none (schema id 0) or unknown
  uint64_t chunk_offset = 0;         ///< file offset of its Chunk record (0: outside chunks)
  uint64_t record_offset = 0;        ///< offset of its record in the chunk's records (or the file)
};
/// Called once per message; returning false stops the reading.
using MessageCallback = std::function<bool(const MessageRef&)>;

/// An Attachment record as read, owning its bytes (CRC checked).
struct Attachment {
  uint64_t log_time = 0;     ///< [ns]
  uint64_t create_time = 0;  ///< [ns]
  std::string name;
  std::string media_type;
  Bytes data;
};

enum class MessageOrder { kFile, kLogTime };

struct ReaderOptions {
  uint64_t max_chunk_size = 256u << 20;  ///< [bytes] larger chunks (and other records) are refused
  uint64_t max_summary_size = 256u << 20;  ///< [bytes] a larger summary is not read
};

class McapReader {
 public:
  /// Opens the file, reads its Header and, when the footer points at one, the
  /// summary (nothing else yet). False with error() when it is not an MCAP file at all.
  bool open(const std::string& path, const ReaderOptions& options = ReaderOptions());
  /// The same on bytes in memory; `name` stands for the file in messages.
  bool open_bytes(Bytes bytes, const std::string& name,
                  const ReaderOptions& options = ReaderOptions());

  const std::string& error() const { return error_; }
  const std::string& name() const { return name_; }
  const Header& header() const { return header_; }
  /// [bytes] the file's size when opened.
  uint64_t file_size() const { return source_ ? source_->size() : 0; }
  /// True when a summary was found and its records decoded.
  bool has_summary() const { return has_summary_; }
  /// From the summary when present, else from the data section (a linear scan).
  const std::map<uint16_t, Schema>& schemas();
  const std::map<uint16_t, Channel>& channels();
  /// The summary's Statistics, or null.
  const Statistics* statistics() const { return has_statistics_ ? &statistics_ : nullptr; }
  /// The summary's chunk indexes by file offset (empty without summary).
  const std::vector<ChunkIndex>& chunk_indexes() const { return summary_chunks_; }
  /// What the linear scan found: one entry per chunk, as its chunk index must say.
  const std::vector<ChunkIndex>& scanned_chunks();
  /// Attachments and metadata records the linear scan found, whatever the summary says.
  const std::vector<AttachmentIndex>& scanned_attachments();
  const std::vector<MetadataIndex>& scanned_metadata();
  /// The data section's own figures (what the Statistics record must say), from the linear scan.
  Statistics scanned_statistics();
  /// Per channel, the messages the linear scan found.
  const std::map<uint16_t, uint64_t>& scanned_message_counts();

  /// Attachments and metadata: the summary's indexes, else those the scan met.
  const std::vector<AttachmentIndex>& attachment_indexes();
  const std::vector<MetadataIndex>& metadata_indexes();
  /// Reads the record an index points at (the attachment's CRC checked); false with error().
  bool read_attachment(const AttachmentIndex& index, Attachment& out);
  bool read_metadata(const MetadataIndex& index, Metadata& out);

  /// Streams every readable message in file order, one chunk in memory at a
  /// time: through the chunk indexes when the summary has them, else by the
  /// linear scan. False when the callback stopped it.
  bool for_each_message(const MessageCallback& callback);
  /// The same, always by the linear scan (what a cut file holds up to its last
  /// complete chunk; recovery).
  bool for_each_scanned_message(const MessageCallback& callback);

  /// Streams every message of the readable chunks in log-time order (ties in file
  /// order, as messages(kLogTime)), merging the chunks: only the chunks whose
  /// time ranges overlap are held at once (one at a time for a recorder's file).
  /// Chunks from the summary's indexes, else from the linear scan; messages
  /// outside chunks are not given. False when the callback stopped it.
  bool for_each_message_by_log_time(const MessageCallback& callback);

  /// Every readable message in memory (for_each_message collected; small files).
  std::vector<RecordedMessage> messages(MessageOrder order = MessageOrder::kFile);
  /// The messages the linear scan finds, whatever the summary says.
  std::vector<RecordedMessage> scanned_messages(MessageOrder order = MessageOrder::kFile);
  /// Bytes after the last complete record of the data section (a cut file).
  uint64_t unreadable_bytes();
  /// Problems the linear scan met (cut file, bad chunks), one line each.
  const std::vector<std::string>& scan_problems();
  /// Structure, CRCs (data section, summary, chunks, attachments) and index
  /// consistency (message, chunk, attachment, metadata indexes, statistics);
  /// one line per problem, empty when the file is sound.
  std::vector<std::string> check();

  /// [bytes] the most the reader's buffers held at once (the memory bound).
  uint64_t peak_buffer_bytes() const { return peak_buffer_; }

 private:
  // A chunk met by the linear scan whose Message Index records are still coming.
  struct PendingChunk {
    bool active = false;
    bool readable = false;
    ChunkIndex found;  // what a chunk index for it must say
    std::map<uint16_t, MessageIndex> indexes;
    std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> messages;  // offset, time
  };
  // One record read from the source: prefix fields and (when asked) its content.
  struct Record {
    uint8_t opcode = 0;
    uint64_t size = 0;   // content length
    uint64_t total = 0;  // prefix + content
  };
  // What a linear scan learns (kept after the first complete scan).
  struct ScanResult {
    std::map<uint16_t, Schema> schemas;
    std::map<uint16_t, Channel> channels;
    std::vector<ChunkIndex> chunks;
    std::vector<AttachmentIndex> attachments;
    std::vector<MetadataIndex> metadata;
    std::map<uint16_t, uint64_t> counts;
    uint64_t message_count = 0;
    uint64_t first_time = 0;
    uint64_t last_time = 0;
    std::map<uint16_t, uint64_t> first_offset;  // channel -> where its first message is
    std::vector<std::string> problems;
    uint64_t unreadable = 0;
  };
  bool start(std::unique_ptr<ByteSource> source, const std::string& name,
             const ReaderOptions& options);
  void read_summary();
  // A linear scan; messages to `callback` when given. False when it stopped it.
  bool scan(const MessageCallback* callback);
  void ensure_scanned();
  bool read_prefix(uint64_t pos, Record& r);
  bool read_content(uint64_t pos, const Record& r, Bytes& out);
  // CRC of `size` bytes at `pos`, read a block at a time.
  bool crc_through(uint64_t pos, uint64_t size, uint32_t& crc);
  bool keep_definition(ScanResult& into, uint8_t opcode, const uint8_t* content, uint64_t size);
  // Reads, checks and decompresses the chunk at `offset`, then its records.
  bool read_chunk(uint64_t offset, const Bytes* content, const MessageCallback* callback,
                  PendingChunk* seen, ScanResult& definitions, std::vector<std::string>& problems,
                  bool& stopped);
  void finish_chunk(PendingChunk& chunk, ScanResult& into);
  bool deliver(const MessageView& m, uint64_t chunk_offset, uint64_t record_offset,
               const ScanResult& definitions, const MessageCallback& callback);
  void count_message(ScanResult& into, const MessageView& m);
  void note_buffers();
  void problem(std::vector<std::string>& problems, uint64_t offset, const std::string& what);

  std::string name_;
  ReaderOptions options_;
  std::unique_ptr<ByteSource> source_;
  std::string error_;
  Header header_;
  uint64_t data_start_ = 0;  // first record after the Header
  // Summary.
  bool has_summary_ = false;
  bool has_statistics_ = false;
  Statistics statistics_;
  std::map<uint16_t, Schema> summary_schemas_;
  std::map<uint16_t, Channel> summary_channels_;
  std::vector<ChunkIndex> summary_chunks_;
  std::vector<AttachmentIndex> summary_attachments_;
  std::vector<MetadataIndex> summary_metadata_;
  std::vector<std::string> summary_problems_;
  // Linear scan (kept once complete).
  bool scanned_ = false;
  ScanResult scan_;
  // Reused buffers: a record's content, a chunk's uncompressed records, CRC blocks.
  Bytes content_;
  Bytes records_;
  Bytes block_;
  uint64_t peak_buffer_ = 0;
};

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_READER_HPP
