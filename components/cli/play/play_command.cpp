// `pasillo play` (see play_command.hpp): one raw writer per played channel, the
// messages streamed in log-time order (mcap::for_each_message_in_log_time: one chunk
// in memory at a time, whatever the file's length) at t0 + (log_time - first) / rate.
#include "components/cli/play/play_command.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <thread>

#include "components/cli/live/live_dds.hpp"
#include "components/cli/record/qos_yaml.hpp"
#include "components/common/cli_checks.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/raw_cdr_type.hpp"
#include "components/common/dds/recorded_message.hpp"
#include "components/common/dds/ros_names.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/mcap/log_time_cursor.hpp"
#include "components/common/mcap/reader.hpp"

namespace pasillo {
namespace cli {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Keep-last depth of a played topic the table does not know and whose recorded
// QoS has no history [samples].
constexpr int kUnknownDepth = 10;
// After the writers matched, before the first sample [ms] (see run_play).
constexpr int kReaderSideGraceMs = 300;

/// One played channel.
struct PlayedTopic {
  std::string dds_topic;
  std::string dds_type;
  fdds::DataWriter* writer = nullptr;
  uint64_t written = 0;
  uint64_t failed = 0;
};

std::string remapped(const std::string& dds_topic, const std::map<std::string, std::string>& map) {
  auto it = map.find(dds_topic);
  return it == map.end() ? dds_topic : it->second;
}

// The writer QoS of a played topic: the table's profile, else what was recorded.
fdds::DataWriterQos played_qos(fdds::Publisher* publisher, const std::string& dds_topic,
                               const mcap::Channel& channel) {
  fdds::DataWriterQos qos;
  const dds::TopicInfo* known = dds::find_topic(dds_topic);
  if (known != nullptr &&
      publisher->get_datawriter_qos_from_profile(known->qos, qos) == ReturnCode_t::RETCODE_OK) {
  } else {
    auto it = channel.metadata.find("offered_qos_profiles");
    const std::vector<OfferedQos> offered = it == channel.metadata.end()
                                                ? std::vector<OfferedQos>{}
                                                : parse_offered_qos_yaml(it->second);
    qos = writer_qos(offered.empty() ? OfferedQos{} : offered.front(), kUnknownDepth);
  }
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.data_sharing().off();
  return qos;
}

// Sleeps until `when`, a SIGINT ending it early; false on shutdown.
bool sleep_until(std::chrono::steady_clock::time_point when, dds::ShutdownSignal& shutdown) {
  using namespace std::chrono;
  while (true) {
    const auto left = when - steady_clock::now();
    if (left <= nanoseconds(0)) return !shutdown.requested();
    if (left > milliseconds(5)) {
      if (shutdown.wait_for(duration_cast<milliseconds>(left - milliseconds(2)))) return false;
    } else {
      std::this_thread::sleep_until(when);
    }
  }
}

}  // namespace

CLI::App* add_play_command(CLI::App& app, PlayOptions* o) {
  CLI::App* cmd =
      app.add_subcommand("play", "publish a recording again with its timing (docs/RECORDING.md)");
  cmd->add_option("FILE", o->path, "MCAP file made by pasillo record (or rosbag2)")->required();
  cmd->add_option("--rate", o->rate, "speed factor (default 1)")->check(cli_checks::positive());
  cmd->add_flag("--loop", o->loop, "start again at the end, until SIGINT");
  cmd->add_option("--topics", o->topics, "play only these topics (rt/scan or /scan)");
  cmd->add_option("--start", o->start_s, "skip the first S seconds of the recording [s]")
      ->check(cli_checks::non_negative());
  cmd->add_option("--remap", o->remap, "publish topic FROM as TO: FROM:=TO (repeatable)");
  cmd->add_option("--wait-s", o->wait_s,
                  "wait at most this long for every writer to match its readers [s] (default 2)")
      ->check(cli_checks::non_negative());
  cmd->add_option("--min-readers", o->min_readers,
                  "the readers every writer waits for, at most --wait-s (default 1)")
      ->check(CLI::Range(0, 1000));
  return cmd;
}

int run_play(const PlayOptions& options) {
  std::map<std::string, std::string> remap;
  for (const std::string& r : options.remap) {
    const std::size_t at = r.find(":=");
    if (at == std::string::npos || at == 0 || at + 2 == r.size()) {
      return fail("play: --remap " + r + ": expected FROM:=TO", kExitBadInput);
    }
    remap[dds::dds_topic_name(r.substr(0, at))] = dds::dds_topic_name(r.substr(at + 2));
  }
  std::vector<std::string> only;
  for (const std::string& t : options.topics) only.push_back(dds::dds_topic_name(t));

  mcap::McapReader reader;
  if (!reader.open(options.path)) return fail("play: " + reader.error(), kExitBadInput);
  const auto& channels = reader.channels();
  const auto& schemas = reader.schemas();
  route_fastdds_log_to_stderr();

  return run_guarded([&]() -> int {
    dds::ShutdownSignal shutdown;
    dds::Node node(node_options(options.dds, "pasillo-play"));
    fdds::DomainParticipant* participant = node.participant();
    fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (publisher == nullptr) throw dds::DdsError("cannot create the player's publisher");

    std::map<uint16_t, PlayedTopic> played;  // by channel id
    for (const auto& [id, channel] : channels) {
      const std::string recorded = dds::dds_topic_name(channel.topic);
      if (!only.empty() && std::find(only.begin(), only.end(), recorded) == only.end()) continue;
      PlayedTopic p;
      p.dds_topic = remapped(recorded, remap);
      p.dds_type = dds::dds_type_name(dds::channel_schema_name(schemas, channel));
      if (p.dds_type.empty()) {
        const dds::TopicInfo* known = dds::find_topic(recorded);
        if (known != nullptr) p.dds_type = dds::dds_type_name(known->type_name);
      }
      if (p.dds_type.empty()) {
        std::fprintf(stderr, "pasillo play: %s: no type name known, not played\n",
                     channel.topic.c_str());
        continue;
      }
      if (participant->find_type(p.dds_type).empty()) {
        fdds::TypeSupport type(new dds::RawCdrType(p.dds_type));
        if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
          throw dds::DdsError("cannot register type " + p.dds_type);
        }
      }
      fdds::Topic* topic =
          participant->create_topic(p.dds_topic, p.dds_type, fdds::TOPIC_QOS_DEFAULT);
      if (topic == nullptr) throw dds::DdsError("cannot create topic " + p.dds_topic);
      p.writer = publisher->create_datawriter(topic, played_qos(publisher, p.dds_topic, channel));
      if (p.writer == nullptr) throw dds::DdsError("cannot create a writer on " + p.dds_topic);
      played[id] = p;
    }
    if (played.empty()) return fail("play: no channel of " + options.path + " to play", 2);

    // Every writer matched (or --wait-s passed): the first samples reach the readers.
    const auto wait_end =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options.wait_s);
    auto all_matched = [&] {
      for (auto& [id, p] : played) {
        fdds::PublicationMatchedStatus status;
        p.writer->get_publication_matched_status(status);
        if (status.current_count < options.min_readers) return false;
      }
      return true;
    };
    while (!all_matched() && std::chrono::steady_clock::now() < wait_end) {
      if (shutdown.wait_for(std::chrono::milliseconds(20))) break;
    }
    // A writer matches before its readers do, and a reader drops samples of a writer it
    // has not matched yet: give the readers' side of discovery this long.
    if (options.wait_s > 0.0) shutdown.wait_for(std::chrono::milliseconds(kReaderSideGraceMs));

    // In log-time order the first played message is the earliest: `start` is known from it on.
    uint64_t start = 0;
    bool have_start = false;
    dds::RawCdrSample sample;
    bool stopped = shutdown.requested();
    while (!stopped) {
      const auto t0 = std::chrono::steady_clock::now();
      mcap::for_each_message_in_log_time(reader, [&](const mcap::MessageRef& ref) {
        const mcap::MessageView& m = ref.message;
        auto it = played.find(m.channel_id);
        if (it == played.end()) return true;
        if (!have_start) {
          start = m.log_time + static_cast<uint64_t>(options.start_s * 1e9);
          have_start = true;
        }
        if (m.log_time < start) return true;
        const double offset_s = static_cast<double>(m.log_time - start) * 1e-9 / options.rate;
        const auto when = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(offset_s));
        if (!sleep_until(when, shutdown)) {
          stopped = true;
          return false;
        }
        sample.bytes.assign(m.data, m.data + m.size);
        if (it->second.writer->write(&sample)) {
          ++it->second.written;
        } else {
          ++it->second.failed;
        }
        return true;
      });
      if (!options.loop) break;
    }

    // The last samples leave before the writers go (a best-effort writer has no acknowledgment).
    shutdown.wait_for(std::chrono::milliseconds(kReaderSideGraceMs));
    bool complete = true;
    for (auto& [id, p] : played) {
      if (!wait_acknowledged(p.writer, 2.0)) complete = false;
      std::printf("%-24s %-40s written %llu failed %llu\n",
                  dds::ros_topic_name(p.dds_topic).c_str(), p.dds_type.c_str(),
                  static_cast<unsigned long long>(p.written),
                  static_cast<unsigned long long>(p.failed));
      if (p.failed > 0) complete = false;
    }
    std::fflush(stdout);
    return complete || stopped ? 0 : kExitNotDone;
  });
}

}  // namespace cli
}  // namespace pasillo
