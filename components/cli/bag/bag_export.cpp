// `pasillo bag export`: the messages of one topic, in file order, decoded with
// the generated type of the channel's schema name. jsonl: one object per line,
// {"log_time_ns", "publish_time_ns", "sequence", "topic", "message"}. csv: the
// columns log_time_ns, publish_time_ns, sequence, then the first message's
// flattened fields (csv_row.hpp); a later message with other fields (a longer
// array) fills the columns it has and is reported, since CSV cannot grow columns.
#include <nlohmann/json.hpp>

#include <map>
#include <set>

#include "components/cli/bag/bag.hpp"
#include "components/cli/bag/bag_open.hpp"
#include "components/cli/bag/csv_row.hpp"
#include "components/cli/bag/message_json.hpp"
#include "components/common/dds/recorded_message.hpp"
#include "components/common/one_line.hpp"

namespace pasillo {
namespace cli {
namespace {

using nlohmann::ordered_json;
using Cells = std::vector<std::pair<std::string, std::string>>;

// The CSV writer: a header from the first row, then rows by column name.
class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}
  // False when the row's columns differ from the header's (it is written anyway).
  bool row(const Cells& cells) {
    if (columns_.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        columns_[cells[i].first] = i;
        out_ << (i ? "," : "") << csv_field(cells[i].first);
      }
      out_ << "\n";
      width_ = cells.size();
    }
    std::vector<const std::string*> line(width_, nullptr);
    bool same = cells.size() == width_;
    for (const auto& cell : cells) {
      auto it = columns_.find(cell.first);
      if (it == columns_.end()) {
        same = false;
      } else {
        line[it->second] = &cell.second;
      }
    }
    for (std::size_t i = 0; i < width_; ++i) {
      out_ << (i ? "," : "") << (line[i] ? csv_field(*line[i]) : std::string());
    }
    out_ << "\n";
    return same;
  }

 private:
  std::ostream& out_;
  std::map<std::string, std::size_t> columns_;
  std::size_t width_ = 0;
};

std::string topic_list(const std::map<uint16_t, mcap::Channel>& channels) {
  std::set<std::string> names;
  for (const auto& kv : channels) names.insert(kv.second.topic);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list.empty() ? "none" : list;
}

}  // namespace

int run_bag_export(const std::string& path, const std::string& topic, const std::string& format,
                   std::ostream& out, std::ostream& err) {
  if (format != "jsonl" && format != "csv") {
    err << "pasillo bag export: unknown format \"" << one_line(format) << "\" (jsonl or csv)\n";
    return 2;
  }
  mcap::McapReader reader;
  if (!open_recording(reader, path, err)) return 2;
  const std::string wanted = dds::recorded_topic_name(topic);
  // The channels of that topic (a restarted recorder may define it again) and their decoders.
  std::map<uint16_t, MessageDecoder> decoders;
  for (const auto& kv : reader.channels()) {
    if (dds::recorded_topic_name(kv.second.topic) != wanted) continue;
    auto schema = reader.schemas().find(kv.second.schema_id);
    const std::string type = schema == reader.schemas().end() ? "" : schema->second.name;
    MessageDecoder decoder = kv.second.message_encoding == "cdr" ? decoder_for(type) : nullptr;
    if (!decoder) {
      err << "pasillo bag: " << one_line(path) << ": topic " << one_line(wanted) << " has type \""
          << one_line(type) << "\" in encoding \"" << one_line(kv.second.message_encoding)
          << "\", which pasillo cannot decode\n";
      return 2;
    }
    decoders[kv.first] = decoder;
  }
  if (decoders.empty()) {
    err << "pasillo bag: " << one_line(path) << ": no topic " << one_line(wanted)
        << " in the recording (topics: " << one_line(topic_list(reader.channels())) << ")\n";
    return 2;
  }
  if (!reader.has_summary()) {
    err << "pasillo bag: " << one_line(path)
        << ": no summary (cut file?): exporting the complete chunks found by a linear scan\n";
  }
  CsvWriter csv(out);
  uint64_t exported = 0;
  uint64_t undecoded = 0;
  uint64_t other_columns = 0;
  reader.for_each_message([&](const mcap::MessageRef& ref) {
    auto decoder = decoders.find(ref.message.channel_id);
    if (decoder == decoders.end()) return true;
    ordered_json message;
    if (!decoder->second(ref.message.data, ref.message.size, message)) {
      ++undecoded;
      err << "pasillo bag: " << one_line(path) << ": offset " << ref.chunk_offset << ": message "
          << ref.message.sequence << " on " << one_line(wanted) << " does not decode as its type\n";
      return true;
    }
    ++exported;
    if (format == "jsonl") {
      ordered_json line{{"log_time_ns", ref.message.log_time},
                        {"publish_time_ns", ref.message.publish_time},
                        {"sequence", ref.message.sequence},
                        {"topic", wanted},
                        {"message", std::move(message)}};
      out << line.dump(-1, ' ', false, ordered_json::error_handler_t::replace) << "\n";
      return true;
    }
    Cells cells{{"log_time_ns", std::to_string(ref.message.log_time)},
                {"publish_time_ns", std::to_string(ref.message.publish_time)},
                {"sequence", std::to_string(ref.message.sequence)}};
    flatten_json(message, "", cells);
    if (!csv.row(cells)) ++other_columns;
    return true;
  });
  if (other_columns > 0) {
    err << "pasillo bag: " << one_line(path) << ": " << other_columns
        << " messages had other fields than the first one's CSV columns (missing cells left "
           "empty, extra fields left out): use --format jsonl\n";
  }
  out.flush();
  return undecoded > 0 || other_columns > 0 ? 1 : 0;
}

}  // namespace cli
}  // namespace pasillo
