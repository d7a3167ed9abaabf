// `pasillo topic list|echo|hz|pub`: what `ros2 topic` gives, over our DDS participant
// profiles and the topic table (components/common/dds/topics.hpp).
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>

#include "components/cli/commands.hpp"
#include "components/cli/live/live_dds.hpp"
#include "components/cli/live/topic_json.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace cli {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using Clock = std::chrono::steady_clock;

int unknown_topic(const std::string& name) {
  return fail("unknown topic '" + name + "' (known: " + dds::known_topic_names() + ")",
              kExitBadInput);
}

// One JSON object on one line of stdout, flushed (invalid UTF-8 replaced, never thrown).
void print_line(const nlohmann::ordered_json& json) {
  const std::string line = json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::fwrite(line.data(), 1, line.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// ---- topic list ---------------------------------------------------------------------

// Gathers (topic, type) -> endpoints from the participant's builtin discovery.
class DiscoveryListener : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                              rtps::WriterDiscoveryInfo&& info) override {
    update(info.info.topicName().to_string(), info.info.typeName().to_string(), info.info.guid(),
           true, info.status != rtps::WriterDiscoveryInfo::REMOVED_WRITER);
  }
  void on_subscriber_discovery(fdds::DomainParticipant* /*participant*/,
                               rtps::ReaderDiscoveryInfo&& info) override {
    update(info.info.topicName().to_string(), info.info.typeName().to_string(), info.info.guid(),
           false, info.status != rtps::ReaderDiscoveryInfo::REMOVED_READER);
  }

  // One line per (topic, type) with at least one live endpoint, sorted by topic.
  void print() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& entry : seen_) {
      const std::size_t writers = entry.second.writers.size();
      const std::size_t readers = entry.second.readers.size();
      if (writers + readers == 0) continue;
      std::printf("%s %s publishers=%zu subscribers=%zu\n", entry.first.first.c_str(),
                  entry.first.second.c_str(), writers, readers);
    }
    std::fflush(stdout);
  }

 private:
  struct Endpoints {
    std::set<rtps::GUID_t> writers;
    std::set<rtps::GUID_t> readers;
  };

  void update(const std::string& topic, const std::string& type, const rtps::GUID_t& guid,
              bool writer, bool alive) {
    std::lock_guard<std::mutex> lock(mutex_);
    Endpoints& e = seen_[{topic, type}];
    std::set<rtps::GUID_t>& set = writer ? e.writers : e.readers;
    if (alive) {
      set.insert(guid);
    } else {
      set.erase(guid);
    }
  }

  std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, Endpoints> seen_;
};

// ---- topic hz -----------------------------------------------------------------------

// Running mean, spread and extremes of a series of periods [s].
class PeriodStats {
 public:
  void add(double period_s) {
    ++count_;
    const double delta = period_s - mean_;
    mean_ += delta / static_cast<double>(count_);
    m2_ += delta * (period_s - mean_);
    min_ = std::min(min_, period_s);
    max_ = std::max(max_, period_s);
  }
  std::size_t count() const { return count_; }
  double min() const { return min_; }
  double max() const { return max_; }
  double std_dev() const { return count_ > 1 ? std::sqrt(m2_ / static_cast<double>(count_)) : 0.0; }

 private:
  std::size_t count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = 0.0;
};

// Arrival times of the samples of one topic: the last `window` periods and all of them.
class ArrivalLog {
 public:
  explicit ArrivalLog(std::size_t window) : window_(window) {}

  void add(Clock::time_point at) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (total_ == 0) first_ = at;
    if (total_ > 0) all_.add(std::chrono::duration<double>(at - last_).count());
    last_ = at;
    ++total_;
    recent_.push_back(at);
    while (recent_.size() > window_ + 1) recent_.pop_front();
  }

  // "samples=N rate_hz=R min_s=.. max_s=.. std_s=.. window=W" over the recent periods.
  void print_window() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (recent_.size() < 2) {
      std::printf("samples=%zu no rate yet\n", total_);
    } else {
      PeriodStats stats;
      for (std::size_t i = 1; i < recent_.size(); ++i) {
        stats.add(std::chrono::duration<double>(recent_[i] - recent_[i - 1]).count());
      }
      const double span = std::chrono::duration<double>(recent_.back() - recent_.front()).count();
      std::printf("samples=%zu rate_hz=%.3f min_s=%.4f max_s=%.4f std_s=%.4f window=%zu\n", total_,
                  span > 0.0 ? static_cast<double>(stats.count()) / span : 0.0, stats.min(),
                  stats.max(), stats.std_dev(), stats.count());
    }
    std::fflush(stdout);
  }

  // "summary samples=N duration_s=D rate_hz=R min_s=.. max_s=.. std_s=.." over every period.
  void print_summary(double duration_s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (total_ < 2) {
      std::printf("summary samples=%zu duration_s=%.3f no rate\n", total_, duration_s);
    } else {
      const double span = std::chrono::duration<double>(last_ - first_).count();
      std::printf(
          "summary samples=%zu duration_s=%.3f rate_hz=%.3f min_s=%.4f max_s=%.4f std_s=%.4f\n",
          total_, duration_s, span > 0.0 ? static_cast<double>(all_.count()) / span : 0.0,
          all_.min(), all_.max(), all_.std_dev());
    }
    std::fflush(stdout);
  }

 private:
  std::mutex mutex_;
  std::size_t window_;
  std::size_t total_ = 0;
  Clock::time_point first_;
  Clock::time_point last_;
  std::deque<Clock::time_point> recent_;
  PeriodStats all_;
};

}  // namespace

int run_topic_list(const TopicListOptions& options) {
  return run_guarded([&] {
    dds::ShutdownSignal shutdown;
    route_fastdds_log_to_stderr();
    DiscoveryListener listener;
    {
      dds::NodeOptions node = node_options(options.dds, "pasillo-topic-list");
      node.listener = &listener;  // attached at creation: no discovery event is missed
      const dds::Node participant(node);
      shutdown.wait_for(std::chrono::milliseconds(static_cast<int64_t>(options.wait_s * 1000.0)));
    }
    listener.print();
    return 0;
  });
}

int run_topic_echo(const TopicEchoOptions& options) {
  const dds::TopicInfo* topic = dds::find_topic(options.topic);
  if (topic == nullptr) return unknown_topic(options.topic);
  const NonFinite non_finite = options.non_finite_strings ? NonFinite::kString : NonFinite::kNull;
  return run_guarded([&] {
    dds::ShutdownSignal shutdown;
    route_fastdds_log_to_stderr();
    std::mutex mutex;
    std::size_t printed = 0;
    const int status = dds::with_topic(*topic, [&](auto descriptor) {
      using Topic = decltype(descriptor);
      using Message = typename Topic::Type;
      dds::Node node(node_options(options.dds, "pasillo-topic-echo"));
      node.make_reader<Topic>([&](const Message& msg, const fdds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        if (options.count != 0 && printed >= options.count) return;
        print_line(to_json(msg, non_finite));
        ++printed;
        if (options.count != 0 && printed >= options.count) shutdown.request();
      });
      const auto start = Clock::now();
      while (!shutdown.wait_for(std::chrono::milliseconds(50))) {
        if (options.timeout_s > 0.0 && seconds_since(start) >= options.timeout_s) {
          std::lock_guard<std::mutex> lock(mutex);
          if (options.count == 0) return 0;
          return fail("timeout after " + seconds_text(options.timeout_s) +
                          " s: " + std::to_string(printed) + " of " +
                          std::to_string(options.count) + " samples on " + topic->name,
                      kExitNotDone);
        }
      }
      return 0;
    });
    return status;
  });
}

int run_topic_hz(const TopicHzOptions& options) {
  const dds::TopicInfo* topic = dds::find_topic(options.topic);
  if (topic == nullptr) return unknown_topic(options.topic);
  return run_guarded([&] {
    dds::ShutdownSignal shutdown;
    route_fastdds_log_to_stderr();
    ArrivalLog log(options.window);
    return dds::with_topic(*topic, [&](auto descriptor) {
      using Topic = decltype(descriptor);
      using Message = typename Topic::Type;
      dds::Node node(node_options(options.dds, "pasillo-topic-hz"));
      node.make_reader<Topic>(
          [&](const Message& /*msg*/, const fdds::SampleInfo& /*info*/) { log.add(Clock::now()); });
      const auto start = Clock::now();
      auto next_print = start + std::chrono::seconds(1);
      const auto end = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options.duration_s));
      for (;;) {
        auto until = next_print;
        if (options.duration_s > 0.0) until = std::min(until, end);
        const auto wait =
            std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
        if (shutdown.wait_for(std::max(wait, std::chrono::milliseconds(0)))) break;
        const auto now = Clock::now();
        if (options.duration_s > 0.0 && now >= end) break;
        if (now >= next_print) {
          log.print_window();
          next_print += std::chrono::seconds(1);
        }
      }
      log.print_summary(seconds_since(start));
      return 0;
    });
  });
}

int run_topic_pub(const TopicPubOptions& options) {
  const dds::TopicInfo* topic = dds::find_topic(options.topic);
  if (topic == nullptr) return unknown_topic(options.topic);
  nlohmann::json json;
  try {
    json = parse_json_text(options.json);
  } catch (const JsonFieldError& e) {
    return fail("invalid JSON for " + options.topic + ": " + e.what(), kExitBadInput);
  }
  return dds::with_topic(*topic, [&](auto descriptor) {
    using Topic = decltype(descriptor);
    using Message = typename Topic::Type;
    Message msg;
    try {
      from_json(json, &msg);
    } catch (const JsonFieldError& e) {
      return fail(std::string(topic->name) + " (" + topic->type_name + "): " + e.what(),
                  kExitBadInput);
    }
    return run_guarded([&] {
      dds::ShutdownSignal shutdown;
      route_fastdds_log_to_stderr();
      dds::Node node(node_options(options.dds, "pasillo-topic-pub"));
      auto* writer = node.make_writer<Topic>();
      if (wait_matched([&] { return writer->matched(); }, options.timeout_s, shutdown)) {
        // The reader may not have matched this writer yet (discovery is not symmetric):
        // give it a moment, so that a best-effort first sample is not dropped.
        shutdown.wait_for(std::chrono::milliseconds(250));
      } else if (!shutdown.requested()) {
        std::fprintf(stderr,
                     "pasillo: warning: no reader matched %s within %g s; publishing anyway\n",
                     topic->name, options.timeout_s);
      }
      const auto period = std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(1.0 / options.rate_hz));
      auto next = Clock::now();
      std::size_t written = 0;
      int readers = 0;
      while (!shutdown.requested() && (options.count == 0 || written < options.count)) {
        readers = std::max(readers, writer->matched());
        if (!writer->write(msg)) {
          return fail("writing " + std::string(topic->name) + " failed", kExitNotDone);
        }
        ++written;
        if (options.count != 0 && written >= options.count) break;
        next += period;
        const auto wait =
            std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now());
        if (shutdown.wait_for(std::max(wait, std::chrono::milliseconds(0)))) break;
      }
      bool acknowledged = wait_acknowledged(writer->get(), options.timeout_s);
      if (options.linger_s > 0.0 && !shutdown.requested()) {
        shutdown.wait_for(
            std::chrono::milliseconds(static_cast<int64_t>(options.linger_s * 1000.0)));
        acknowledged = wait_acknowledged(writer->get(), options.timeout_s) && acknowledged;
      }
      std::printf("published %zu sample%s on %s (%d reader%s matched%s)\n", written,
                  written == 1 ? "" : "s", topic->name, readers, readers == 1 ? "" : "s",
                  acknowledged ? "" : ", not all acknowledged");
      std::fflush(stdout);
      return 0;
    });
  });
}

}  // namespace cli
}  // namespace pasillo
