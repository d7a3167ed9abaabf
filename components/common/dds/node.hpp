// A component's DDS participant, created from a Fast DDS XML profile, with
// typed writers and readers made from a topic descriptor of topics.hpp (name, type
// and QoS profile written once there; QoS lives in deploy/profiles/qos.xml).
#ifndef PASILLO_COMPONENTS_COMMON_DDS_NODE_HPP
#define PASILLO_COMPONENTS_COMMON_DDS_NODE_HPP

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pasillo {
namespace dds {

/// A DDS set-up failure (profile file, profile name, entity creation); one-line message.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Participant profile used when none is named.
constexpr const char* kDefaultProfile = "loopback";

/// How a Node creates its participant.
struct NodeOptions {
  std::string name;          ///< participant name, usually the component name
  std::string profile;       ///< participant profile in <profiles_dir>/<profile>.xml; empty:
                             ///< $PASILLO_DDS_PROFILE, else kDefaultProfile
  std::string identity;      ///< security identity (secure profile); empty: $PASILLO_IDENTITY,
                             ///< else `name` without its "pasillo-" prefix
  std::string profiles_dir;  ///< empty: $PASILLO_PROFILES_DIR, else the source deploy/profiles
  int domain_id = -1;        ///< DDS domain, 0..232; < 0: $ROS_DOMAIN_ID, else 0
  /// Attached at creation (so no discovery event is missed); not owned, must outlive the Node.
  eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr;
};

/// The domain id to use: requested when >= 0, else $ROS_DOMAIN_ID, else 0; throws DdsError
/// when out of 0..232 or $ROS_DOMAIN_ID is not a number.
int resolve_domain_id(int requested);
/// The profiles folder: dir when not empty, else $PASILLO_PROFILES_DIR, else the compiled-in
/// deploy/profiles of the source tree.
std::string resolve_profiles_dir(const std::string& dir);

/// Non-template part of a Reader: the Fast DDS listener and the counters.
class ReaderBase : public eprosima::fastdds::dds::DataReaderListener {
 public:
  /// Samples lost before reaching the reader (best effort gaps) [samples].
  uint64_t lost() const { return lost_.load(); }
  /// Writers currently matched [writers].
  int matched() const { return matched_.load(); }
  /// The Fast DDS reader (owned by the Node).
  eprosima::fastdds::dds::DataReader* get() const { return reader_; }

  /// Fast DDS callback: counts lost samples.
  void on_sample_lost(eprosima::fastdds::dds::DataReader* reader,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override;
  /// Fast DDS callback: tracks matched writers.
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;

 protected:
  friend class Node;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<uint64_t> lost_{0};
  std::atomic<int> matched_{0};
};

/// A typed reader: calls the callback, on a DDS thread, once per valid sample.
template <class PubSubType>
class Reader : public ReaderBase {
 public:
  /// The generated message type.
  using Message = typename PubSubType::type;
  /// Called for each valid sample taken.
  using Callback = std::function<void(const Message&, const eprosima::fastdds::dds::SampleInfo&)>;

  /// Keeps the callback; the Node attaches the reader.
  explicit Reader(Callback callback) : callback_(std::move(callback)) {}

  /// Fast DDS callback: takes every available sample.
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && callback_) callback_(sample_, info);
    }
  }

 private:
  Callback callback_;
  Message sample_;
};

/// Non-template part of a Writer, so that the Node can own every writer.
class WriterBase {
 public:
  /// Writers are deleted through the base.
  virtual ~WriterBase() = default;
};

/// A typed writer (owned by the Node).
template <class PubSubType>
class Writer : public WriterBase {
 public:
  /// The generated message type.
  using Message = typename PubSubType::type;

  /// Wraps an existing Fast DDS writer.
  explicit Writer(eprosima::fastdds::dds::DataWriter* writer) : writer_(writer) {}
  /// Publishes one sample; false when Fast DDS refuses it.
  bool write(const Message& message) { return writer_->write(const_cast<Message*>(&message)); }
  /// Readers currently matched [readers].
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  /// The Fast DDS writer.
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }
  /// Points this Writer at another Fast DDS writer of the same topic and Node.
  void reset(eprosima::fastdds::dds::DataWriter* writer) { writer_ = writer; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
};

/// One participant with one publisher and one subscriber; deletes every entity it made.
class Node {
 public:
  /// Loads <profiles_dir>/qos.xml and <profiles_dir>/<profile>.xml and creates the
  /// participant on the resolved domain; throws DdsError naming the file or profile.
  explicit Node(const NodeOptions& options);
  /// Deletes readers, writers, topics and the participant.
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// A writer on a topic of the table (topics.hpp: its name, type and QoS profile);
  /// throws DdsError.
  template <class Topic>
  Writer<typename Topic::PubSubType>* make_writer() {
    return make_writer<typename Topic::PubSubType>(Topic::name, Topic::qos);
  }
  /// A reader on a topic of the table; callback runs on a DDS thread; throws DdsError.
  template <class Topic>
  Reader<typename Topic::PubSubType>* make_reader(
      typename Reader<typename Topic::PubSubType>::Callback callback) {
    return make_reader<typename Topic::PubSubType>(Topic::name, Topic::qos, std::move(callback));
  }

  /// A writer on topic with the data_writer QoS profile qos_profile (a name known only at
  /// run time, e.g. in tests of bad profiles; components use the descriptor form); throws
  /// DdsError.
  template <class PubSubType>
  Writer<PubSubType>* make_writer(const std::string& topic, const std::string& qos_profile) {
    eprosima::fastdds::dds::Topic* t =
        topic_for(topic, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    auto writer = std::make_unique<Writer<PubSubType>>(create_writer(t, qos_profile));
    Writer<PubSubType>* raw = writer.get();
    writers_.push_back(std::move(writer));
    return raw;
  }

  /// A reader on topic with the data_reader QoS profile qos_profile (see make_writer);
  /// callback runs on a DDS thread; throws DdsError.
  template <class PubSubType>
  Reader<PubSubType>* make_reader(const std::string& topic, const std::string& qos_profile,
                                  typename Reader<PubSubType>::Callback callback) {
    eprosima::fastdds::dds::Topic* t =
        topic_for(topic, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    auto reader = std::make_unique<Reader<PubSubType>>(std::move(callback));
    attach_reader(t, qos_profile, reader.get());
    Reader<PubSubType>* raw = reader.get();
    readers_.push_back(std::move(reader));
    return raw;
  }

  /// A new Fast DDS writer on the topic of `like` with `qos` (for QoS that a running
  /// writer cannot change for its remote readers: swap it in with Writer::reset, then
  /// delete_raw_writer the old one); throws DdsError. Not from a listener callback.
  eprosima::fastdds::dds::DataWriter* create_raw_writer_like(
      eprosima::fastdds::dds::DataWriter* like, const eprosima::fastdds::dds::DataWriterQos& qos);
  /// Deletes a writer made by create_raw_writer_like (or swapped out of a Writer).
  void delete_raw_writer(eprosima::fastdds::dds::DataWriter* writer);

  /// True when the participant runs DDS Security (the secure profile).
  bool secure() const { return secure_; }
  /// The Fast DDS participant.
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  /// The domain id in use.
  int domain_id() const { return domain_id_; }

 private:
  eprosima::fastdds::dds::Topic* topic_for(const std::string& name,
                                           eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic,
                                                    const std::string& qos_profile);
  void attach_reader(eprosima::fastdds::dds::Topic* topic, const std::string& qos_profile,
                     ReaderBase* reader);
  void destroy();

  int domain_id_ = 0;
  bool secure_ = false;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<std::unique_ptr<WriterBase>> writers_;
  std::vector<std::unique_ptr<ReaderBase>> readers_;
};

}  // namespace dds
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DDS_NODE_HPP
