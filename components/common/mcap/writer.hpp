// McapWriter: writes an MCAP file (https://mcap.dev/spec) from serialised
// messages as given (no re-serialisation): chunked and compressed, a Message
// Index after every chunk, and at close the Data End, the summary (schemas,
// channels, statistics, chunk indexes), summary offsets and the footer, every
// CRC filled in; attachments and metadata between chunks, indexed in the
// summary. Profile "ros2" by default (schema encoding "ros2msg",
// message encoding "cdr" are the caller's strings).
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_WRITER_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_WRITER_HPP

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "components/common/mcap/compression.hpp"
#include "components/common/mcap/records.hpp"

namespace pasillo {
namespace mcap {

struct WriterOptions {
  Compression compression = Compression::kZstd;
  uint64_t chunk_size = 768 * 1024;  ///< [bytes] uncompressed records before a chunk ends
  std::string profile = "ros2";
  std::string library = "pasillo";
  bool overwrite = false;  ///< false: opening an existing file fails
};

class McapWriter {
 public:
  McapWriter() = default;
  ~McapWriter();  ///< closes the file if still open
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Creates `path` and writes the magic and the Header; false with error().
  bool open(const std::string& path, const WriterOptions& options = WriterOptions());

  /// Registers a schema (written at once, before any chunk that uses it); its id (1, 2, ...).
  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::string& text);
  /// Registers a channel on a schema id (0: none); its id (1, 2, ...).
  uint16_t add_channel(uint16_t schema_id, const std::string& topic,
                       const std::string& message_encoding, const StringMap& metadata = {});

  /// Stores a file (e.g. a component's configuration) as an Attachment record
  /// between chunks, CRC filled in, and lists it in the summary.
  bool add_attachment(const std::string& name, const std::string& media_type, uint64_t log_time_ns,
                      uint64_t create_time_ns, const Bytes& data);
  /// Stores a named string map as a Metadata record and lists it in the summary.
  bool add_metadata(const std::string& name, const StringMap& metadata);

  /// Appends one message to the current chunk, which ends when it reaches the chunk size.
  bool write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
             const uint8_t* data, std::size_t size);

  /// Ends the current chunk and hands everything to the kernel (fsync too when
  /// `sync`): a process killed afterwards leaves a file readable up to here.
  bool flush(bool sync = false);

  /// Ends the chunk, writes Data End, the summary and the footer; false with error().
  bool close();

  bool is_open() const { return file_ != nullptr; }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }
  const Statistics& statistics() const { return stats_; }

 private:
  void reset();                  // the state of a new, empty file
  bool put(const Bytes& bytes);  // to the file, counted and CRC'd in the data section
  bool end_chunk();
  bool fail(const std::string& what);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::string error_;
  WriterOptions options_;
  uint64_t offset_ = 0;    // bytes written so far
  uint32_t data_crc_ = 0;  // CRC of the data section so far
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics stats_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  // The open chunk: uncompressed records, its time range, its message index.
  Bytes chunk_;
  uint64_t chunk_start_time_ = 0;
  uint64_t chunk_end_time_ = 0;
  std::map<uint16_t, MessageIndex> chunk_index_;
  Bytes scratch_;
  Bytes compressed_;
};

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_WRITER_HPP
