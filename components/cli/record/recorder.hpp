// The recorder: a participant whose listener sees every writer appear, a raw
// reader per selected topic with a QoS every writer seen matches, and an MCAP
// writer that gets each sample's bytes as received (log time = receive time,
// publish time = source timestamp). Counts per topic what arrived, what was
// written, and what was lost and why.
#ifndef PASILLO_COMPONENTS_CLI_RECORD_RECORDER_HPP
#define PASILLO_COMPONENTS_CLI_RECORD_RECORDER_HPP

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/WriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "components/cli/record/attached_files.hpp"
#include "components/cli/record/qos_yaml.hpp"
#include "components/cli/record/recording_files.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/raw_cdr_type.hpp"
#include "components/common/mcap/writer.hpp"

namespace pasillo {
namespace cli {

/// What one topic gave and what could not be kept.
struct TopicCounts {
  std::string topic;              ///< DDS name
  std::string type;               ///< DDS type name
  uint64_t received = 0;          ///< samples taken [samples]
  uint64_t written = 0;           ///< samples in the files [samples]
  uint64_t written_in_file = 0;   ///< samples in the current (last) file [samples]
  uint64_t lost = 0;              ///< samples DDS reported lost before the reader [samples]
  uint64_t rejected = 0;          ///< samples the reader's resource limits refused [samples]
  uint64_t write_errors = 0;      ///< samples the file did not take [samples]
  uint64_t incompatible_qos = 0;  ///< writers whose QoS no reader could match [events]
  bool schema = true;             ///< false: recorded without a .msg definition
};

/// What the recorder is asked to do (from RecordOptions).
struct RecorderSettings {
  std::vector<std::string> topics;  ///< DDS names; empty with all
  bool all = false;
  std::vector<std::string> exclude;  ///< DDS names
  mcap::Compression compression = mcap::Compression::kZstd;
  double split_size_mb = 0.0;
  double split_duration_s = 0.0;
  std::vector<AttachedFile> attachments;  ///< stored at the start of every file
};

/// The name of the Metadata record each file ends with: per topic (ROS name),
/// "TOPIC.received", ".written", ".lost", ".rejected" over the whole recording so
/// far, and ".written_in_file" for this file (decimal strings).
constexpr const char* kSummaryMetadataName = "pasillo.record.summary";

class Recorder : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// Opens the first file of `files` (throws std::runtime_error when it cannot).
  Recorder(const RecorderSettings& settings, RecordingFiles& files);
  ~Recorder() override;
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Joins DDS (node options with this recorder as the participant listener).
  void start(dds::NodeOptions options);
  /// From the main thread: subscribes to the topics discovered since the last call
  /// (and remakes a reader whose writers changed); ends the chunk after `flush`;
  /// starts the next file when the split size or duration is reached. False on a
  /// file error (error()).
  bool tick(bool flush);
  /// Deletes the readers and closes the file; false on a file error.
  bool stop();

  /// The per-topic counts, by topic name.
  std::vector<TopicCounts> counts();
  /// The summary Metadata record's map of `counts` (see kSummaryMetadataName).
  static mcap::StringMap summary_metadata(const std::vector<TopicCounts>& counts);
  /// Every file written so far.
  std::vector<std::string> files();
  const std::string& error() const { return error_; }

  /// Fast DDS: a writer appeared, changed or left (queued for tick()).
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

 private:
  struct Subscription;
  class RawListener;
  struct WriterEvent {
    bool removed = false;
    std::string topic;
    std::string type;
    eprosima::fastrtps::rtps::GUID_t guid;
    eprosima::fastdds::dds::WriterQos qos;
  };

  bool selected(const std::string& topic) const;
  void handle(const WriterEvent& event);
  void make_reader(Subscription& s);
  uint16_t channel_in_current_file(Subscription& s);
  bool open_next_file();
  bool close_file();
  std::vector<TopicCounts> counts_locked() const;
  void store(Subscription& s, const dds::RawCdrSample& sample,
             const eprosima::fastdds::dds::SampleInfo& info);

  RecorderSettings settings_;
  RecordingFiles& files_;
  std::unique_ptr<dds::Node> node_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex events_mutex_;
  std::vector<WriterEvent> events_;
  // Below: guarded by mutex_ (reader threads store, the main thread ticks).
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Subscription>> subscriptions_;
  // A fresh writer per file: McapWriter::open after close() keeps the previous
  // file's schemas, channels and chunk indexes.
  std::unique_ptr<mcap::McapWriter> writer_ = std::make_unique<mcap::McapWriter>();
  std::map<std::string, uint16_t> schema_ids_;  // schema name -> id in the current file
  std::vector<std::string> paths_;
  int64_t file_started_ns_ = 0;  // steady clock
  std::string error_;
};

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_RECORD_RECORDER_HPP
