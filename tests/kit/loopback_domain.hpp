// The DDS half of the loopback test kit: an isolated domain (a reserved
// domain id, the loopback-only profile) with a participant, typed samplers
// that keep what they receive, and waits for matching with a timeout.
#ifndef PASILLO_TESTS_KIT_LOOPBACK_DOMAIN_HPP
#define PASILLO_TESTS_KIT_LOOPBACK_DOMAIN_HPP

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "components/common/dds/node.hpp"
#include "tests/kit/child_process.hpp"
#include "tests/kit/time_scale.hpp"

namespace pasillo {
namespace kit {

/// Every sample of one topic, kept in arrival order.
template <class PubSubType>
class Sampler {
 public:
  using Message = typename PubSubType::type;

  /// Waits until at least `n` samples arrived or `timeout_s` passed; true when they did [s].
  bool wait_for(std::size_t n, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, std::chrono::duration<double>(scaled(timeout_s)),
                        [&] { return samples_.size() >= n; });
  }
  /// A copy of the samples so far.
  std::vector<Message> samples() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }
  /// The last sample, if any.
  std::optional<Message> last() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (samples_.empty()) return std::nullopt;
    return samples_.back();
  }
  std::size_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_.size();
  }
  /// Writers matched to this sampler's reader.
  int matched() const { return reader_ != nullptr ? reader_->matched() : 0; }

  /// Called from the reader's DDS thread.
  void add(const Message& m) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      samples_.push_back(m);
    }
    cv_.notify_all();
  }
  dds::Reader<PubSubType>* reader_ = nullptr;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Message> samples_;
};

/// A path in the source tree (deploy files, scenarios, scripts).
inline std::string source_path(const std::string& relative) {
  return std::string(PASILLO_SOURCE_DIR) + "/" + relative;
}

/// A sampler of `topic` on `node` with the data_reader QoS profile `qos`; the
/// caller keeps it alive as long as the node (its reader's callback uses it).
template <class PubSubType>
std::shared_ptr<Sampler<PubSubType>> make_sampler(dds::Node& node, const std::string& topic,
                                                  const std::string& qos) {
  auto sampler = std::make_shared<Sampler<PubSubType>>();
  Sampler<PubSubType>* raw = sampler.get();
  sampler->reader_ = node.make_reader<PubSubType>(
      topic, qos,
      [raw](const typename PubSubType::type& m, const eprosima::fastdds::dds::SampleInfo&) {
        raw->add(m);
      });
  return sampler;
}

/// A participant of this test on a domain no other process holds, with the
/// loopback profile of the source tree; env() is what child components need.
class LoopbackDomain {
 public:
  explicit LoopbackDomain(const std::string& name = "test")
      : domain_id_(fresh_domain_id()),
        profiles_dir_(std::string(PASILLO_SOURCE_DIR) + "/deploy/profiles") {
    dds::NodeOptions options;
    options.name = name;
    options.profiles_dir = profiles_dir_;
    options.domain_id = domain_id_;
    node_ = std::make_unique<dds::Node>(options);
  }

  int domain_id() const { return domain_id_; }
  dds::Node& node() { return *node_; }
  /// Environment entries that put a child component on this domain and profiles.
  std::vector<std::string> env() const { return component_env(domain_id_, profiles_dir_); }

  /// A sampler of `topic` with the data_reader QoS profile `qos`.
  template <class PubSubType>
  std::shared_ptr<Sampler<PubSubType>> sample(const std::string& topic, const std::string& qos) {
    auto sampler = make_sampler<PubSubType>(*node_, topic, qos);
    samplers_.push_back(sampler);
    return sampler;
  }

  /// A writer of `topic` with the data_writer QoS profile `qos`.
  template <class PubSubType>
  dds::Writer<PubSubType>* writer(const std::string& topic, const std::string& qos) {
    return node_->make_writer<PubSubType>(topic, qos);
  }

  /// Waits until `writer` has at least `readers` matched readers [s].
  template <class PubSubType>
  static bool wait_matched(dds::Writer<PubSubType>* writer, int readers, double timeout_s) {
    return wait_until([&] { return writer->matched() >= readers; }, timeout_s);
  }

 private:
  int domain_id_;
  std::string profiles_dir_;
  std::unique_ptr<dds::Node> node_;
  std::vector<std::shared_ptr<void>> samplers_;
};

}  // namespace kit
}  // namespace pasillo

#endif  // PASILLO_TESTS_KIT_LOOPBACK_DOMAIN_HPP
