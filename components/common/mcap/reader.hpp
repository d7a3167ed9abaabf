// McapReader: reads an MCAP file (https://mcap.dev/spec). The summary when the
// footer points at one (schemas, channels, statistics, chunk indexes);
// otherwise, and for recovery and checking, a linear scan of the data section
// that stops at the last complete record of a cut file and says how many bytes
// it could not read. Decompresses chunks (zstd, lz4, none), gives messages in
// file or log-time order, and check() verifies CRCs and index consistency.
// Every problem is one line: "FILE: offset N: what".
#ifndef PASILLO_COMPONENTS_COMMON_MCAP_READER_HPP
#define PASILLO_COMPONENTS_COMMON_MCAP_READER_HPP

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "components/common/mcap/records.hpp"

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

enum class MessageOrder { kFile, kLogTime };

struct ReaderOptions {
  uint64_t max_chunk_size = 256u << 20;  ///< [bytes] larger uncompressed chunks are refused
};

class McapReader {
 public:
  /// Reads the file, its Header and, when the footer points at one, the summary.
  /// False with error() when it is not an MCAP file at all.
  bool open(const std::string& path, const ReaderOptions& options = ReaderOptions());
  /// The same on bytes in memory; `name` stands for the file in messages.
  bool open_bytes(Bytes bytes, const std::string& name,
                  const ReaderOptions& options = ReaderOptions());

  const std::string& error() const { return error_; }
  const Header& header() const { return header_; }
  /// True when a summary was found and its records decoded.
  bool has_summary() const { return has_summary_; }
  /// From the summary when present, else from the data section.
  const std::map<uint16_t, Schema>& schemas();
  const std::map<uint16_t, Channel>& channels();
  /// The summary's Statistics, or null.
  const Statistics* statistics() const { return has_statistics_ ? &statistics_ : nullptr; }
  const std::vector<ChunkIndex>& chunk_indexes() const { return summary_chunks_; }

  /// Every readable message: through the chunk indexes when the summary has
  /// them, else by the linear scan (what a cut file holds up to its last
  /// complete chunk).
  std::vector<RecordedMessage> messages(MessageOrder order = MessageOrder::kFile);
  /// The messages the linear scan finds, whatever the summary says.
  std::vector<RecordedMessage> scanned_messages(MessageOrder order = MessageOrder::kFile);
  /// Bytes after the last complete record of the data section (a cut file).
  uint64_t unreadable_bytes();
  /// Structure, CRCs (data section, summary, each chunk) and index consistency;
  /// one line per problem, empty when the file is sound.
  std::vector<std::string> check();

 private:
  // A chunk met by the linear scan and the Message Index records after it.
  struct ScannedChunk {
    ChunkIndex found;  // what a chunk index for it must say
    std::map<uint16_t, MessageIndex> indexes;
    std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> messages;  // offset, time
    bool readable = false;
  };
  bool start(const std::string& name, const ReaderOptions& options);
  void read_summary();
  void scan();
  // A Schema or Channel record met by a scan (in a chunk or between them) is kept.
  bool keep_definition(uint8_t opcode, const uint8_t* content, uint64_t size);
  bool read_chunk(uint64_t offset, std::vector<RecordedMessage>* out, ScannedChunk* seen,
                  std::vector<std::string>& problems);
  void problem(std::vector<std::string>& problems, uint64_t offset, const std::string& what);

  std::string name_;
  ReaderOptions options_;
  Bytes file_;
  std::string error_;
  Header header_;
  // Summary.
  bool has_summary_ = false;
  bool has_statistics_ = false;
  Statistics statistics_;
  std::map<uint16_t, Schema> summary_schemas_;
  std::map<uint16_t, Channel> summary_channels_;
  std::vector<ChunkIndex> summary_chunks_;
  std::vector<std::string> summary_problems_;
  // Linear scan (done once, on demand).
  bool scanned_ = false;
  std::map<uint16_t, Schema> scan_schemas_;
  std::map<uint16_t, Channel> scan_channels_;
  std::vector<RecordedMessage> scan_messages_;
  std::vector<ScannedChunk> scan_chunks_;
  std::vector<std::string> scan_problems_;
  uint64_t unreadable_ = 0;
};

}  // namespace mcap
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_MCAP_READER_HPP
