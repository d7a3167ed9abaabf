// The recorder (see recorder.hpp). Threads: Fast DDS's discovery thread queues
// writer events; the main thread (tick) turns them into readers and owns the
// files' rotation; each reader's listener thread takes samples and stores them.
// Readers are made and deleted without holding mutex_, which the listeners take.
#include "components/cli/record/recorder.hpp"

#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "components/common/dds/logging.hpp"
#include "components/common/dds/msg_definitions.hpp"
#include "components/common/dds/ros_names.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace cli {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Keep-last depth of every recorder reader: 10 s of scans at 40 Hz [samples].
constexpr int32_t kReaderDepth = 400;

int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

uint64_t wall_ns() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
}

std::shared_ptr<spdlog::logger> logger() {
  static std::shared_ptr<spdlog::logger> log = dds::make_logger("record");
  return log;
}

const char* reliability_name(fdds::ReliabilityQosPolicyKind kind) {
  return kind == fdds::BEST_EFFORT_RELIABILITY_QOS ? "best_effort" : "reliable";
}

const char* durability_name(fdds::DurabilityQosPolicyKind kind) {
  return kind == fdds::VOLATILE_DURABILITY_QOS ? "volatile" : "transient_local";
}

}  // namespace

/// One recorded topic.
struct Recorder::Subscription {
  TopicCounts counts;
  std::string ros_type;  // "" when the DDS type name is not of ROS form
  const dds::MsgDefinition* definition = nullptr;
  std::map<rtps::GUID_t, fdds::WriterQos> writers;
  fdds::Topic* topic = nullptr;
  fdds::DataReader* reader = nullptr;
  std::unique_ptr<RawListener> listener;
  fdds::DataReaderQos qos;  // of the reader in use
  uint16_t channel_id = 0;  // in the current file, 0 before it is added
  uint32_t sequence = 0;
  uint64_t lost_before = 0;  // lost and rejected by readers deleted since
  uint64_t rejected_before = 0;
  std::set<std::string> conflicting_types;  // writers of another type (ignored), logged once
};

/// A raw reader's listener: stores samples, keeps the loss statuses.
class Recorder::RawListener : public fdds::DataReaderListener {
 public:
  RawListener(Recorder* recorder, Subscription* subscription)
      : recorder_(recorder), subscription_(subscription) {}

  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) recorder_->store(*subscription_, sample_, info);
    }
  }
  void on_sample_lost(fdds::DataReader* /*reader*/, const fdds::SampleLostStatus& s) override {
    lost.store(static_cast<uint64_t>(s.total_count));
  }
  void on_sample_rejected(fdds::DataReader* /*reader*/,
                          const fdds::SampleRejectedStatus& s) override {
    rejected.store(static_cast<uint64_t>(s.total_count));
  }
  void on_requested_incompatible_qos(fdds::DataReader* reader,
                                     const fdds::RequestedIncompatibleQosStatus& s) override {
    const uint64_t before = incompatible.exchange(static_cast<uint64_t>(s.total_count));
    if (before == 0) {
      logger()->warn("incompatible_qos topic={} policy_id={} (a writer this reader cannot match)",
                     reader->get_topicdescription()->get_name(), s.last_policy_id);
    }
  }

  std::atomic<uint64_t> lost{0};
  std::atomic<uint64_t> rejected{0};
  std::atomic<uint64_t> incompatible{0};

 private:
  Recorder* recorder_;
  Subscription* subscription_;
  dds::RawCdrSample sample_;
};

Recorder::Recorder(const RecorderSettings& settings, RecordingFiles& files)
    : settings_(settings), files_(files) {
  if (!open_next_file()) throw std::runtime_error(error_);
}

Recorder::~Recorder() {
  stop();
}

void Recorder::start(dds::NodeOptions options) {
  options.listener = this;
  node_ = std::make_unique<dds::Node>(options);
  subscriber_ = node_->participant()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (subscriber_ == nullptr) throw dds::DdsError("cannot create the recorder's subscriber");
}

void Recorder::on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                                      rtps::WriterDiscoveryInfo&& info) {
  WriterEvent event;
  event.removed = info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER;
  event.topic = info.info.topicName().to_string();
  event.type = info.info.typeName().to_string();
  event.guid = info.info.guid();
  event.qos = info.info.m_qos;
  std::lock_guard<std::mutex> lock(events_mutex_);
  events_.push_back(std::move(event));
}

bool Recorder::selected(const std::string& topic) const {
  if (std::find(settings_.exclude.begin(), settings_.exclude.end(), topic) !=
      settings_.exclude.end()) {
    return false;
  }
  if (settings_.all) return true;
  return std::find(settings_.topics.begin(), settings_.topics.end(), topic) !=
         settings_.topics.end();
}

bool Recorder::tick(bool flush) {
  std::vector<WriterEvent> events;
  {
    std::lock_guard<std::mutex> lock(events_mutex_);
    events.swap(events_);
  }
  for (const WriterEvent& event : events) handle(event);

  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_->is_open()) return error_.empty();
  if (flush && !writer_->flush(true)) {
    error_ = writer_->error();
    return false;
  }
  bool next = false;
  if (settings_.split_duration_s > 0.0 &&
      static_cast<double>(steady_ns() - file_started_ns_) >= settings_.split_duration_s * 1e9) {
    next = true;
  }
  if (settings_.split_size_mb > 0.0) {
    struct stat st {};
    if (::stat(writer_->path().c_str(), &st) == 0 &&
        static_cast<double>(st.st_size) >= settings_.split_size_mb * 1024.0 * 1024.0) {
      next = true;
    }
  }
  if (next && (!close_file() || !open_next_file())) return false;
  return true;
}

void Recorder::handle(const WriterEvent& event) {
  if (!selected(event.topic)) return;
  auto it = subscriptions_.find(event.topic);
  if (event.removed) {
    if (it != subscriptions_.end()) it->second->writers.erase(event.guid);
    return;
  }
  if (it == subscriptions_.end()) {
    auto s = std::make_unique<Subscription>();
    s->counts.topic = event.topic;
    s->counts.type = event.type;
    s->ros_type = dds::ros_type_name(event.type);
    const dds::TopicInfo* known = dds::find_topic(event.topic);
    if (s->ros_type.empty() && known != nullptr) s->ros_type = known->type_name;
    s->definition = dds::find_msg_definition(s->ros_type);
    s->counts.schema = s->definition != nullptr;
    if (s->definition == nullptr) {
      logger()->warn(
          "no_schema topic={} type={}: no .msg definition in idl/, recorded without "
          "a schema",
          event.topic, event.type);
    }
    it = subscriptions_.emplace(event.topic, std::move(s)).first;
  }
  Subscription& s = *it->second;
  if (event.type != s.counts.type) {
    if (s.conflicting_types.insert(event.type).second) {
      logger()->warn("type_conflict topic={} type={} recorded_type={}: writer ignored", event.topic,
                     event.type, s.counts.type);
    }
    return;
  }
  s.writers[event.guid] = event.qos;
  make_reader(s);
}

void Recorder::make_reader(Subscription& s) {
  // A QoS every writer seen matches: best effort if one is, transient local if all are.
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  bool best_effort = false;
  bool all_transient = true;
  bool all_exclusive = true;
  std::vector<fdds::DataRepresentationId_t> representations;
  for (const auto& [guid, w] : s.writers) {
    best_effort |= w.m_reliability.kind == fdds::BEST_EFFORT_RELIABILITY_QOS;
    all_transient &= w.m_durability.kind != fdds::VOLATILE_DURABILITY_QOS;
    all_exclusive &= w.m_ownership.kind == fdds::EXCLUSIVE_OWNERSHIP_QOS;
    for (fdds::DataRepresentationId_t r : w.representation.m_value) {
      if (std::find(representations.begin(), representations.end(), r) == representations.end()) {
        representations.push_back(r);
      }
    }
  }
  qos.reliability().kind =
      best_effort ? fdds::BEST_EFFORT_RELIABILITY_QOS : fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind =
      all_transient ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.ownership().kind = all_exclusive ? fdds::EXCLUSIVE_OWNERSHIP_QOS : fdds::SHARED_OWNERSHIP_QOS;
  if (!representations.empty()) qos.type_consistency().representation.m_value = representations;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kReaderDepth;
  qos.resource_limits().max_samples = kReaderDepth;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = kReaderDepth;
  qos.resource_limits().allocated_samples = 16;
  qos.endpoint().history_memory_policy = rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  qos.data_sharing().off();

  if (s.reader != nullptr) {
    const fdds::DataReaderQos& old = s.qos;
    if (old.reliability().kind == qos.reliability().kind &&
        old.durability().kind == qos.durability().kind &&
        old.ownership().kind == qos.ownership().kind &&
        old.type_consistency().representation.m_value ==
            qos.type_consistency().representation.m_value) {
      return;  // the reader in use matches every writer
    }
    s.lost_before += s.listener->lost.load();
    s.rejected_before += s.listener->rejected.load();
    subscriber_->delete_datareader(s.reader);
    s.reader = nullptr;
  }
  fdds::DomainParticipant* participant = node_->participant();
  if (s.topic == nullptr) {
    if (participant->find_type(s.counts.type).empty()) {
      fdds::TypeSupport type(new dds::RawCdrType(s.counts.type));
      if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
        logger()->error("cannot register type {} (topic {})", s.counts.type, s.counts.topic);
        return;
      }
    }
    s.topic = participant->create_topic(s.counts.topic, s.counts.type, fdds::TOPIC_QOS_DEFAULT);
    if (s.topic == nullptr) {
      logger()->error("cannot create topic {} (type {})", s.counts.topic, s.counts.type);
      return;
    }
  }
  s.listener = std::make_unique<RawListener>(this, &s);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    channel_in_current_file(s);
  }
  s.qos = qos;
  s.reader =
      subscriber_->create_datareader(s.topic, qos, s.listener.get(), fdds::StatusMask::all());
  if (s.reader == nullptr) {
    logger()->error("cannot create a reader on {}", s.counts.topic);
    return;
  }
  logger()->info("subscribed topic={} type={} reliability={} durability={} writers={}",
                 s.counts.topic, s.counts.type, reliability_name(qos.reliability().kind),
                 durability_name(qos.durability().kind), s.writers.size());
}

uint16_t Recorder::channel_in_current_file(Subscription& s) {
  if (s.channel_id != 0 || !writer_->is_open()) return s.channel_id;
  uint16_t schema_id = 0;
  if (s.definition != nullptr) {
    auto it = schema_ids_.find(s.ros_type);
    if (it == schema_ids_.end()) {
      it = schema_ids_
               .emplace(s.ros_type, writer_->add_schema(s.ros_type, "ros2msg", s.definition->full))
               .first;
    }
    schema_id = it->second;
  }
  std::vector<OfferedQos> offered;
  for (const auto& [guid, w] : s.writers) offered.push_back(offered_qos(w));
  const mcap::StringMap metadata{{"offered_qos_profiles", offered_qos_yaml(offered)}};
  s.channel_id =
      writer_->add_channel(schema_id, dds::ros_topic_name(s.counts.topic), "cdr", metadata);
  return s.channel_id;
}

bool Recorder::open_next_file() {
  mcap::WriterOptions options;
  options.compression = settings_.compression;
  std::string path = files_.next();
  writer_ = std::make_unique<mcap::McapWriter>();
  if (!writer_->open(path, options)) {
    error_ = writer_->error();
    return false;
  }
  paths_.push_back(path);
  file_started_ns_ = steady_ns();
  const uint64_t attached_at = wall_ns();
  for (const AttachedFile& file : settings_.attachments) {
    if (!writer_->add_attachment(file.name, file.media_type, attached_at, file.create_time_ns,
                                 file.data)) {
      error_ = writer_->error();
      return false;
    }
    logger()->info("attached name={} media_type={} bytes={} path={}", file.name, file.media_type,
                   file.data.size(), file.path);
  }
  schema_ids_.clear();
  logger()->info("file path={}", path);
  for (auto& [name, s] : subscriptions_) {
    s->channel_id = 0;
    s->counts.written_in_file = 0;
    if (s->reader != nullptr) channel_in_current_file(*s);
  }
  return true;
}

bool Recorder::close_file() {
  if (!writer_->is_open()) return true;
  if (!writer_->add_metadata(kSummaryMetadataName, summary_metadata(counts_locked())) ||
      !writer_->close()) {
    error_ = writer_->error();
    return false;
  }
  return true;
}

void Recorder::store(Subscription& s, const dds::RawCdrSample& sample,
                     const fdds::SampleInfo& info) {
  const int64_t received = info.reception_timestamp.to_ns();
  const uint64_t log_time = received > 0 ? static_cast<uint64_t>(received) : wall_ns();
  const int64_t source = info.source_timestamp.to_ns();
  const uint64_t publish_time = source > 0 ? static_cast<uint64_t>(source) : log_time;
  std::lock_guard<std::mutex> lock(mutex_);
  ++s.counts.received;
  const uint16_t channel = channel_in_current_file(s);
  if (channel == 0 || !writer_->write(channel, s.sequence, log_time, publish_time,
                                      sample.bytes.data(), sample.bytes.size())) {
    if (s.counts.write_errors++ == 0) {
      logger()->error("write_error topic={} error=\"{}\"", s.counts.topic,
                      writer_->is_open() ? writer_->error() : "no file open");
    }
    if (writer_->is_open() && error_.empty()) error_ = writer_->error();
    return;
  }
  ++s.sequence;
  ++s.counts.written;
  ++s.counts.written_in_file;
}

bool Recorder::stop() {
  if (subscriber_ != nullptr) {
    for (auto& [name, s] : subscriptions_) {
      if (s->reader == nullptr) continue;
      s->lost_before += s->listener->lost.load();
      s->rejected_before += s->listener->rejected.load();
      s->counts.incompatible_qos += s->listener->incompatible.load();
      subscriber_->delete_datareader(s->reader);
      s->reader = nullptr;
    }
    for (auto& [name, s] : subscriptions_) {
      if (s->topic != nullptr) node_->participant()->delete_topic(s->topic);
      s->topic = nullptr;
    }
    node_->participant()->delete_subscriber(subscriber_);
    subscriber_ = nullptr;
  }
  node_.reset();
  std::lock_guard<std::mutex> lock(mutex_);
  return close_file();
}

std::vector<TopicCounts> Recorder::counts() {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_locked();
}

std::vector<TopicCounts> Recorder::counts_locked() const {
  std::vector<TopicCounts> out;
  for (auto& [name, s] : subscriptions_) {
    TopicCounts c = s->counts;
    c.lost = s->lost_before;
    c.rejected = s->rejected_before;
    if (s->reader != nullptr) {
      c.lost += s->listener->lost.load();
      c.rejected += s->listener->rejected.load();
      c.incompatible_qos += s->listener->incompatible.load();
    }
    out.push_back(c);
  }
  return out;
}

mcap::StringMap Recorder::summary_metadata(const std::vector<TopicCounts>& counts) {
  mcap::StringMap out;
  for (const TopicCounts& c : counts) {
    const std::string topic = dds::ros_topic_name(c.topic);
    out[topic + ".received"] = std::to_string(c.received);
    out[topic + ".written"] = std::to_string(c.written);
    out[topic + ".written_in_file"] = std::to_string(c.written_in_file);
    out[topic + ".lost"] = std::to_string(c.lost);
    out[topic + ".rejected"] = std::to_string(c.rejected);
  }
  return out;
}

std::vector<std::string> Recorder::files() {
  std::lock_guard<std::mutex> lock(mutex_);
  return paths_;
}

}  // namespace cli
}  // namespace pasillo
