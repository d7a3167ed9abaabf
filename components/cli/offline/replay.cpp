// replay_recording(): feed, pair and compare (see replay.hpp).
#include "components/cli/offline/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include "components/cli/offline/navigator_replay.hpp"
#include "components/common/dds/conversions.hpp"
#include "components/common/dds/recorded_message.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace cli {
namespace {

using StampKey = uint64_t;  // sec << 32 | nanosec: the exact scan stamp

StampKey key_of(const builtin_interfaces::msg::Time& t) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(t.sec())) << 32) | t.nanosec();
}

uint32_t float_bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

std::string where(const Recording& recording, const std::string& topic, std::size_t i) {
  return recording.path() + ": " + topic + " message " + std::to_string(i + 1);
}

// What the recording says the source navigator did with the scans of one stamp.
struct StampEvidence {
  std::vector<pasillo::msg::YawCommand> commands;  // distinct sequence numbers, in log time
  std::vector<uint32_t> sequences;                 // every navigated scan (commands, telemetry)
  std::size_t fed = 0;                             // scans of this stamp fed so far
  std::size_t paired = 0;                          // commands paired so far
};

template <class Topic, class F>
bool for_each_decoded(const Recording& recording, F&& f, std::string* error) {
  const std::string topic = dds::recorded_topic_name(Topic::name);
  const auto& messages = recording.messages(topic);
  typename Topic::Type msg;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    if (!dds::decode_recorded<typename Topic::PubSubType>(messages[i], &msg)) {
      *error = where(recording, topic, i) + ": cannot decode the CDR bytes as " + Topic::type_name;
      return false;
    }
    f(msg, messages[i]);
  }
  return true;
}

void add_sequence(StampEvidence* e, uint32_t sequence) {
  if (std::find(e->sequences.begin(), e->sequences.end(), sequence) == e->sequences.end()) {
    e->sequences.push_back(sequence);
  }
}

// The recorded commands and telemetry of the source, by stamp.
bool gather_evidence(const Recording& recording, const std::string& source,
                     std::map<StampKey, StampEvidence>* evidence, ReplayReport* report,
                     std::string* error) {
  const bool commands_ok = for_each_decoded<dds::YawCmdTopic>(
      recording,
      [&](const pasillo::msg::YawCommand& cmd, const mcap::RecordedMessage&) {
        if (cmd.source() != source) return;
        StampEvidence& e = (*evidence)[key_of(cmd.stamp())];
        for (const auto& kept : e.commands) {
          if (kept.sequence_number() == cmd.sequence_number()) {
            ++report->held_copies;  // the hold's re-send of the same command
            return;
          }
        }
        e.commands.push_back(cmd);
        add_sequence(&e, cmd.sequence_number());
        ++report->commands;
      },
      error);
  if (!commands_ok) return false;
  return for_each_decoded<dds::NavTelemetryTopic>(
      recording,
      [&](const pasillo::msg::NavTelemetry& t, const mcap::RecordedMessage&) {
        if (t.source() == source)
          add_sequence(&(*evidence)[key_of(t.stamp())], t.sequence_number());
      },
      error);
}

void compare(const pasillo::msg::YawCommand& recorded, bool replayed_ok, double tolerance,
             ReplayRow* row) {
  row->recorded = true;
  row->recorded_yaw = recorded.yaw_rad();
  row->recorded_situation = recorded.situation();
  if (!replayed_ok) {  // the recorded navigator steered from a scan the replay rejects
    row->error_rad = std::numeric_limits<double>::infinity();
    return;
  }
  row->exact = float_bits(row->recorded_yaw) == float_bits(row->replayed_yaw);
  const double a = row->recorded_yaw, b = row->replayed_yaw;
  if (std::isnan(a) || std::isnan(b)) {
    row->error_rad = std::isnan(a) && std::isnan(b) ? 0.0 : std::numeric_limits<double>::infinity();
  } else {
    row->error_rad = std::fabs(a - b);
  }
  row->agrees = row->error_rad <= tolerance;
}

void summarise(ReplayReport* report) {
  std::vector<double> errors;
  for (std::size_t i = 0; i < report->rows.size(); ++i) {
    const ReplayRow& row = report->rows[i];
    if (!row.recorded || !row.fed) continue;
    ++report->paired;
    errors.push_back(row.error_rad);
    report->exact += row.exact;
    report->agrees += row.agrees;
    if (!row.rejected && row.recorded_situation != row.replayed_situation) {
      ++report->situation_mismatches;
    }
    if (!row.agrees && !report->first_divergence) report->first_divergence = i;
    SituationAgreement& s = report->by_situation[row.recorded_situation];
    ++s.paired;
    s.exact += row.exact;
    s.agrees += row.agrees;
    s.max_error_rad = std::max(s.max_error_rad, row.error_rad);
    report->max_error_rad = std::max(report->max_error_rad, row.error_rad);
  }
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    const std::size_t n = errors.size();
    report->median_error_rad = n % 2 ? errors[n / 2] : 0.5 * (errors[n / 2 - 1] + errors[n / 2]);
  }
}

}  // namespace

std::string situation_label(uint8_t code) {
  if (code <= static_cast<uint8_t>(core::Situation::kNoValidData)) {
    return core::situation_name(static_cast<core::Situation>(code));
  }
  return "code " + std::to_string(code);
}

bool recorded_sources(const Recording& recording, std::vector<std::string>* sources,
                      std::string* error) {
  std::set<std::string> found;
  const bool ok = for_each_decoded<dds::YawCmdTopic>(
      recording,
      [&](const pasillo::msg::YawCommand& cmd, const mcap::RecordedMessage&) {
        found.insert(cmd.source());
      },
      error);
  sources->assign(found.begin(), found.end());
  return ok;
}

bool replay_recording(const Recording& recording, const ReplaySetup& setup, ReplayReport* report,
                      std::string* error) {
  *report = ReplayReport();
  report->source = setup.source;
  std::vector<std::string> sources;
  if (!recorded_sources(recording, &sources, error)) return false;
  for (const std::string& s : sources) {
    if (s != setup.source) report->other_sources.push_back(s);
  }
  std::map<StampKey, StampEvidence> evidence;
  if (!gather_evidence(recording, setup.source, &evidence, report, error)) return false;

  // The recorded selections, applied in log-time order before each scan.
  std::vector<std::pair<uint64_t, pasillo::msg::NavigatorSelect>> selections;
  if (setup.follow_selections &&
      !for_each_decoded<dds::NavSelectTopic>(
          recording,
          [&](const pasillo::msg::NavigatorSelect& s, const mcap::RecordedMessage& m) {
            selections.emplace_back(m.log_time, s);
          },
          error)) {
    return false;
  }
  std::size_t next_selection = 0;
  std::optional<pasillo::msg::NavigatorSelect> last_selection;

  NavigatorReplay navigator(setup.config, setup.source);
  pasillo::msg::YawCommand replayed;
  std::optional<uint32_t> last_sequence;
  std::size_t index = 0;
  const bool decoded = for_each_decoded<dds::ScanFilteredTopic>(
      recording,
      [&](const sensor_msgs::msg::LaserScan& scan, const mcap::RecordedMessage& m) {
        for (; next_selection < selections.size() && selections[next_selection].first <= m.log_time;
             ++next_selection) {
          last_selection = selections[next_selection].second;
          report->selections += navigator.select(*last_selection);
        }
        ReplayRow row;
        row.scan_index = index++;
        row.stamp_s = dds::to_seconds(scan.header().stamp());
        const auto found = evidence.find(key_of(scan.header().stamp()));
        StampEvidence* e = found == evidence.end() ? nullptr : &found->second;
        const bool consumed = e != nullptr && e->fed < e->sequences.size();
        row.fed = setup.feed == ReplayFeed::kAll || consumed;
        if (!row.fed) {
          ++report->not_consumed;
          report->rows.push_back(row);
          return;
        }
        if (consumed) {
          // The recorded navigator's sequence: a step back is a restarted process
          // (fresh state, the latest selection again); a jump, scans not recorded.
          const uint32_t sequence = e->sequences[e->fed++];
          if (last_sequence && sequence < *last_sequence) {
            ++report->restarts;
            navigator.restart();
            if (last_selection) navigator.select(*last_selection);
          } else if (last_sequence && sequence > *last_sequence + 1) {
            ++report->sequence_gaps;
          }
          last_sequence = sequence;
        }
        ++report->fed;
        const bool ok = navigator.step(scan, &replayed);
        row.rejected = !ok;
        report->rejected += !ok;
        if (ok) {
          row.replayed_yaw = replayed.yaw_rad();
          row.replayed_situation = replayed.situation();
        }
        if (e != nullptr && e->paired < e->commands.size()) {
          compare(e->commands[e->paired++], ok, setup.tolerance_rad, &row);
        } else {
          ++report->fed_without_command;
        }
        report->rows.push_back(row);
      },
      error);
  if (!decoded) return false;
  for (const auto& [key, e] : evidence) report->unpaired_commands += e.commands.size() - e.paired;
  summarise(report);
  return true;
}

}  // namespace cli
}  // namespace pasillo
