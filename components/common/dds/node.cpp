// Node: participant creation from the XML profiles and entity bookkeeping.
#include "components/common/dds/node.hpp"

#include "components/common/dds/participant_environment.hpp"
#include "components/common/dds/participant_identity.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cerrno>
#include <cstdlib>
#include <fstream>

#ifndef PASILLO_PROFILES_DIR
#define PASILLO_PROFILES_DIR "deploy/profiles"
#endif

#if defined(__SANITIZE_ADDRESS__)
// Sanitized builds only: Fast DDS 2.9 deletes its statistics readers
// (StatisticsReaderImpl) through a base of another size, a new-delete-type-mismatch
// inside libfastrtps that would abort every DDS process at shutdown. Other checks stay on.
extern "C" const char* __asan_default_options() {
  return "new_delete_type_mismatch=0";
}
#endif

namespace pasillo {
namespace dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr int kMaxDomainId = 232;

void load_profiles_file(const std::string& path) {
  if (!std::ifstream(path).good()) throw DdsError("cannot read profiles file " + path);
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot parse profiles file " + path);
  }
}

}  // namespace

int resolve_domain_id(int requested) {
  int id = requested;
  if (id < 0) {
    const char* env = std::getenv("ROS_DOMAIN_ID");
    if (env == nullptr || *env == '\0') return 0;
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(env, &end, 10);
    if (errno != 0 || *end != '\0' || value < 0 || value > kMaxDomainId) {
      throw DdsError(std::string("ROS_DOMAIN_ID '") + env + "' is not a domain id in 0..232");
    }
    id = static_cast<int>(value);
  }
  if (id > kMaxDomainId) {
    throw DdsError("domain id " + std::to_string(id) + " is outside 0..232");
  }
  return id;
}

std::string resolve_profiles_dir(const std::string& dir) {
  if (!dir.empty()) return dir;
  const char* env = std::getenv("PASILLO_PROFILES_DIR");
  if (env != nullptr && *env != '\0') return env;
  return PASILLO_PROFILES_DIR;
}

void ReaderBase::on_sample_lost(fdds::DataReader* /*reader*/,
                                const fdds::SampleLostStatus& status) {
  lost_.store(static_cast<uint64_t>(status.total_count));
}

void ReaderBase::on_subscription_matched(fdds::DataReader* /*reader*/,
                                         const fdds::SubscriptionMatchedStatus& info) {
  matched_.store(info.current_count);
}

Node::Node(const NodeOptions& options) {
  domain_id_ = resolve_domain_id(options.domain_id);
  const std::string dir = resolve_profiles_dir(options.profiles_dir);
  const EnvLookup env = process_environment();
  const std::string profile = resolve_profile(options.profile, env);
  load_profiles_file(dir + "/qos.xml");
  load_profiles_file(dir + "/" + profile + ".xml");

  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("no participant profile '" + profile + "' in " + dir + "/" + profile + ".xml");
  }
  const std::string identity = resolve_identity(options.identity, options.name, env);
  apply_environment(qos, profile, identity, env);
  if (!options.name.empty()) qos.name(options.name);
  for (const auto& property : qos.properties().properties()) {
    if (property.name() == "dds.sec.auth.plugin" && !property.value().empty()) secure_ = true;
  }
  // Who this participant is, for `pasillo doctor` (docs/DOCTOR.md).
  announce_identity(qos,
                    local_identity("", options.name, profile, secure_ ? identity : std::string()));
  // The participant listener gets discovery and the other statuses, but never the
  // data statuses: a participant listener that takes DATA_ON_READERS or
  // DATA_AVAILABLE would keep the readers' own on_data_available from firing.
  fdds::StatusMask mask = fdds::StatusMask::none();
  if (options.listener != nullptr) {
    mask = fdds::StatusMask::all();
    mask >> fdds::StatusMask::data_on_readers() >> fdds::StatusMask::data_available();
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id_), qos,
                                             options.listener, mask);
  if (participant_ == nullptr) {
    throw DdsError("cannot create a participant with profile '" + profile + "' on domain " +
                   std::to_string(domain_id_));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    destroy();
    throw DdsError("cannot create the publisher or subscriber");
  }
}

Node::~Node() {
  destroy();
}

void Node::destroy() {
  if (participant_ != nullptr) {
    participant_->set_listener(nullptr);
    // Readers first: their callbacks may still write through this node's writers.
    if (subscriber_ != nullptr) subscriber_->delete_contained_entities();
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }
  topics_.clear();
  readers_.clear();
  writers_.clear();
}

fdds::Topic* Node::topic_for(const std::string& name, fdds::TypeSupport type) {
  auto it = topics_.find(name);
  if (it != topics_.end()) {
    if (it->second->get_type_name() != type.get_type_name()) {
      throw DdsError("topic " + name + " already has type " + it->second->get_type_name());
    }
    return it->second;
  }
  const std::string type_name = type.get_type_name();
  if (!participant_->find_type(type_name).empty()) {
    // Already registered by another topic of the same type.
  } else if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register type " + type_name);
  }
  fdds::Topic* topic = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw DdsError("cannot create topic " + name);
  topics_[name] = topic;
  return topic;
}

fdds::DataWriter* Node::create_writer(fdds::Topic* topic, const std::string& qos_profile) {
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(qos_profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("no data_writer profile '" + qos_profile + "' (topic " + topic->get_name() +
                   ")");
  }
  fdds::DataWriter* writer = publisher_->create_datawriter(topic, qos);
  if (writer == nullptr) {
    throw DdsError("cannot create a writer on " + topic->get_name() + " with profile '" +
                   qos_profile + "'");
  }
  return writer;
}

fdds::DataWriter* Node::create_raw_writer_like(fdds::DataWriter* like,
                                               const fdds::DataWriterQos& qos) {
  fdds::Topic* topic = like->get_topic();
  fdds::DataWriter* writer = publisher_->create_datawriter(topic, qos, nullptr);
  if (writer == nullptr) throw DdsError("cannot create a new writer on " + topic->get_name());
  return writer;
}

void Node::delete_raw_writer(fdds::DataWriter* writer) {
  if (publisher_->delete_datawriter(writer) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot delete a writer on " + writer->get_topic()->get_name());
  }
}

void Node::attach_reader(fdds::Topic* topic, const std::string& qos_profile, ReaderBase* reader) {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(qos_profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("no data_reader profile '" + qos_profile + "' (topic " + topic->get_name() +
                   ")");
  }
  reader->reader_ = subscriber_->create_datareader(topic, qos, reader);
  if (reader->reader_ == nullptr) {
    throw DdsError("cannot create a reader on " + topic->get_name() + " with profile '" +
                   qos_profile + "'");
  }
}

}  // namespace dds
}  // namespace pasillo
