// `pasillo bag info|export|check|recover` in process, on recordings written as
// `pasillo record` writes them (bag_recording.hpp): info's figures against the
// known file, exported LaserScan ranges equal to the floats serialised (jsonl
// and csv, +inf and NaN included), every planted fault found by check with its
// file and offset, cut files recovered to exactly their complete chunks, and
// one-line errors for bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

#include "components/cli/bag/bag.hpp"
#include "components/common/mcap/reader.hpp"
#include "tests/components/bag/bag_recording.hpp"
#include "tests/components/mcap/mcap_test_files.hpp"

namespace pasillo {
namespace cli {
namespace {

using bag_test::kBeams;
using mcap::Compression;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The float a JSON value or CSV cell stands for ("nan", "inf" as written by to_json).
float float_of(const std::string& text) {
  if (text == "nan") return std::nanf("");
  if (text == "inf") return INFINITY;
  if (text == "-inf") return -INFINITY;
  return static_cast<float>(std::stod(text));
}
float float_of(const nlohmann::json& j) {
  return j.is_string() ? float_of(j.get<std::string>()) : static_cast<float>(j.get<double>());
}
bool same_float(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof(a)) == 0;
}

class BagCommands : public ::testing::TestWithParam<Compression> {
 protected:
  void SetUp() override {
    mcap::McapWriter writer;
    recording_ =
        bag_test::write_recording(writer, mcap_test::scratch_path("flight.mcap"), GetParam(), 400);
    ASSERT_EQ(recording_.scans, 400u) << writer.error();
  }
  void TearDown() override { std::remove(recording_.path.c_str()); }
  bag_test::Recording recording_;
};

TEST_P(BagCommands, InfoFiguresOfAKnownFile) {
  std::ostringstream out, err;
  ASSERT_EQ(run_bag_info(recording_.path, true, out, err), 0) << err.str();
  const auto j = nlohmann::json::parse(out.str());
  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(recording_.path));
  EXPECT_EQ(j["size_bytes"], reader.file_size());
  EXPECT_EQ(j["summary"], true);
  EXPECT_EQ(j["start_ns"], bag_test::kStartNs);
  EXPECT_EQ(j["end_ns"], bag_test::kStartNs + 399 * bag_test::kScanPeriodNs + 1000000);
  EXPECT_EQ(j["start"], "2025-12-22T05:58:59.000000000Z");
  EXPECT_NEAR(j["duration_s"].get<double>(), 399 * 0.025 + 0.001, 1e-9);
  EXPECT_EQ(j["message_count"], 600u);
  EXPECT_EQ(j["chunk_count"], reader.chunk_indexes().size());
  EXPECT_GT(j["chunk_count"].get<int>(), 3);
  const std::string name =
      GetParam() == Compression::kNone ? "none" : mcap::compression_name(GetParam());
  EXPECT_EQ(j["compression"][name], reader.chunk_indexes().size());
  ASSERT_EQ(j["topics"].size(), 2u);
  EXPECT_EQ(j["topics"][0]["topic"], "/scan");
  EXPECT_EQ(j["topics"][0]["type"], "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(j["topics"][0]["count"], 400u);
  EXPECT_NEAR(j["topics"][0]["rate_hz"].get<double>(), 400 / (399 * 0.025 + 0.001), 1e-9);
  EXPECT_EQ(j["topics"][1]["topic"], "/yaw_cmd");
  EXPECT_EQ(j["topics"][1]["count"], 200u);
  ASSERT_EQ(j["attachments"].size(), 2u);
  EXPECT_EQ(j["attachments"][0]["name"], "config/navigator.yaml");
  EXPECT_EQ(j["attachments"][0]["media_type"], "application/yaml");
  EXPECT_EQ(j["metadata"][0]["metadata"]["version"], "0.14");

  std::ostringstream text;
  ASSERT_EQ(run_bag_info(recording_.path, false, text, err), 0);
  EXPECT_NE(text.str().find("duration:     9.976 s\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("  /scan  sensor_msgs/msg/LaserScan  400 messages  40.10 Hz\n"),
            std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("  config/filter.yaml  application/yaml  5 bytes\n"),
            std::string::npos);
  EXPECT_NE(text.str().find("  pasillo: version=0.14\n"), std::string::npos);
}

TEST_P(BagCommands, ExportJsonlRangesExact) {
  std::ostringstream out, err;
  ASSERT_EQ(run_bag_export(recording_.path, "rt/scan", "jsonl", out, err), 0) << err.str();
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 400u);
  for (uint32_t i = 0; i < lines.size(); ++i) {
    const auto j = nlohmann::json::parse(lines[i]);
    ASSERT_EQ(j["sequence"], i);
    ASSERT_EQ(j["topic"], "/scan");
    ASSERT_EQ(j["log_time_ns"], bag_test::kStartNs + i * bag_test::kScanPeriodNs);
    const auto want = bag_test::scan_message(i);
    const auto& ranges = j["message"]["ranges"];
    ASSERT_EQ(ranges.size(), kBeams);
    for (uint32_t k = 0; k < kBeams; ++k) {
      ASSERT_TRUE(same_float(float_of(ranges[k]), want.ranges()[k]))
          << "scan " << i << " beam " << k << ": " << ranges[k] << " vs " << want.ranges()[k];
    }
    ASSERT_EQ(j["message"]["header"]["frame_id"], "laser");
    ASSERT_TRUE(same_float(float_of(j["message"]["angle_increment"]), want.angle_increment()));
  }
  std::ostringstream yaw;
  ASSERT_EQ(run_bag_export(recording_.path, "/yaw_cmd", "jsonl", yaw, err), 0) << err.str();
  const auto yaw_lines = lines_of(yaw.str());
  ASSERT_EQ(yaw_lines.size(), 200u);
  const auto last = nlohmann::json::parse(yaw_lines.back());
  EXPECT_EQ(last["message"]["source"], "nav-a");
  EXPECT_EQ(last["message"]["sequence_number"], 199);
  EXPECT_TRUE(
      same_float(float_of(last["message"]["yaw_rad"]), bag_test::yaw_message(199).yaw_rad()));
}

TEST_P(BagCommands, ExportCsvOneColumnPerRange) {
  std::ostringstream out, err;
  ASSERT_EQ(run_bag_export(recording_.path, "/scan", "csv", out, err), 0) << err.str();
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 401u);
  std::vector<std::string> header;
  {
    std::istringstream h(lines[0]);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  ASSERT_EQ(header.size(), 3u + 3 + 7 + kBeams);  // times, sequence; header; 7 floats; ranges
  EXPECT_EQ(header[0], "log_time_ns");
  EXPECT_EQ(header[3], "header.stamp.sec") << lines[0].substr(0, 200);
  EXPECT_EQ(header[13], "ranges[0]");
  EXPECT_EQ(header.back(), "ranges[1080]");
  for (uint32_t i = 0; i < 400; ++i) {
    std::vector<std::string> cells;
    std::istringstream row(lines[i + 1]);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), header.size()) << i;
    const auto want = bag_test::scan_message(i);
    for (uint32_t k = 0; k < kBeams; ++k) {
      ASSERT_TRUE(same_float(float_of(cells[13 + k]), want.ranges()[k])) << i << " " << k;
    }
  }
}

TEST_P(BagCommands, CheckSoundFile) {
  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(recording_.path));
  std::ostringstream out, err;
  EXPECT_EQ(run_bag_check(recording_.path, out, err), 0) << out.str();
  EXPECT_EQ(out.str(), recording_.path + ": ok (600 messages, " +
                           std::to_string(reader.chunk_indexes().size()) +
                           " chunks, 2 attachments, 1 metadata; CRCs and indexes consistent)\n");
}

TEST_P(BagCommands, RecoverCutFilesToTheirCompleteChunks) {
  const mcap::Bytes file = mcap_test::read_whole(recording_.path);
  mcap::McapReader whole;
  ASSERT_TRUE(whole.open(recording_.path));
  const auto chunks = whole.chunk_indexes();
  const auto all = whole.messages();
  const std::string cut_path = mcap_test::scratch_path("cut.mcap");
  const std::string out_path = mcap_test::scratch_path("cut.recovered.mcap");
  for (int n = 1; n <= 12; ++n) {
    const uint64_t cut = file.size() * static_cast<uint64_t>(n) / 13;
    mcap_test::write_whole(cut_path,
                           mcap::Bytes(file.begin(), file.begin() + static_cast<long>(cut)));
    std::remove(out_path.c_str());
    std::ostringstream out, err;
    ASSERT_EQ(run_bag_recover(cut_path, "", out, err), 0) << err.str();
    EXPECT_NE(out.str().find("wrote " + out_path + "\n"), std::string::npos) << out.str();
    std::size_t complete = 0;
    for (const auto& m : all) {
      for (const auto& c : chunks) {
        complete +=
            c.chunk_start_offset == m.chunk_offset && c.chunk_start_offset + c.chunk_length <= cut;
      }
    }
    EXPECT_NE(out.str().find(", " + std::to_string(complete) + " messages"), std::string::npos)
        << "cut " << cut << ": " << out.str();
    std::ostringstream check_out;
    EXPECT_EQ(run_bag_check(out_path, check_out, err), 0) << check_out.str();
    std::ostringstream exported;
    const int status = run_bag_export(out_path, "/scan", "jsonl", exported, err);
    if (complete == 0) {
      EXPECT_NE(status, 1);
      continue;
    }
    ASSERT_EQ(status, 0) << err.str();
    const auto lines = lines_of(exported.str());
    std::size_t scans = 0;
    for (std::size_t i = 0; i < complete; ++i) scans += all[i].channel_id == 1;
    ASSERT_EQ(lines.size(), scans) << "cut " << cut;
    const auto j = nlohmann::json::parse(lines.back());
    const auto want = bag_test::scan_message(static_cast<uint32_t>(scans - 1));
    for (uint32_t k = 0; k < kBeams; ++k) {
      ASSERT_TRUE(same_float(float_of(j["message"]["ranges"][k]), want.ranges()[k]));
    }
  }
  std::remove(cut_path.c_str());
  std::remove(out_path.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Compressions, BagCommands,
    ::testing::Values(Compression::kNone, Compression::kZstd, Compression::kLz4),
    [](const ::testing::TestParamInfo<Compression>& p) {
      return std::string(p.param == Compression::kNone ? "none" : mcap::compression_name(p.param));
    });

// Each planted fault: exit 1 and a line naming the file and the offset of the fault.
class BagCheckFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    mcap::McapWriter writer;
    path_ = mcap_test::scratch_path("faults.mcap");
    ASSERT_EQ(bag_test::write_recording(writer, path_, Compression::kZstd, 120, 64 * 1024).scans,
              120u);
    file_ = mcap_test::read_whole(path_);
    mcap::McapReader reader;
    ASSERT_TRUE(reader.open(path_));
    chunks_ = reader.chunk_indexes();
    attachments_ = reader.attachment_indexes();
    ASSERT_GE(chunks_.size(), 3u);
  }
  void TearDown() override { std::remove(path_.c_str()); }
  // Problems of the file with `bad` written over it.
  std::string check(const mcap::Bytes& bad, int* status) {
    mcap_test::write_whole(path_, bad);
    std::ostringstream out, err;
    *status = run_bag_check(path_, out, err);
    for (const auto& line : lines_of(out.str())) {
      EXPECT_EQ(line.rfind(path_ + ": offset ", 0), 0u) << line;
    }
    return out.str();
  }
  void expect_found(const mcap::Bytes& bad, uint64_t offset, const std::string& what) {
    int status = 0;
    const std::string problems = check(bad, &status);
    EXPECT_EQ(status, 1);
    EXPECT_NE(problems.find(path_ + ": offset " + std::to_string(offset) + ": " + what),
              std::string::npos)
        << problems;
  }
  std::string path_;
  mcap::Bytes file_;
  std::vector<mcap::ChunkIndex> chunks_;
  std::vector<mcap::AttachmentIndex> attachments_;
};

TEST_F(BagCheckFaults, ChunkCompressedBytes) {
  mcap::Bytes bad = file_;
  bad[chunks_[1].chunk_start_offset + chunks_[1].chunk_length - 10] ^= 0x01;
  int status = 0;
  const std::string problems = check(bad, &status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(
      problems.find(path_ + ": offset " + std::to_string(chunks_[1].chunk_start_offset) + ": "),
      std::string::npos)
      << problems;
  EXPECT_NE(problems.find("data section CRC"), std::string::npos) << problems;
}

TEST_F(BagCheckFaults, AttachmentData) {
  mcap::Bytes bad = file_;
  bad[attachments_[1].offset + attachments_[1].length - 6] ^= 0x01;
  expect_found(bad, attachments_[1].offset, "attachment \"config/filter.yaml\": CRC");
}

TEST_F(BagCheckFaults, SummaryByte) {
  mcap::Bytes bad = file_;
  const uint64_t start = mcap_test::summary_start(bad);
  bad[start + 30] ^= 0x01;
  expect_found(bad, start, "summary CRC");
}

TEST_F(BagCheckFaults, ChunkIndexLength) {
  mcap::Bytes bad = file_;
  bad[mcap_test::summary_record(bad, mcap::Opcode::kChunkIndex, 2) + 24] ^= 0x01;  // chunk_length
  mcap_test::refresh_summary_crc(bad);
  expect_found(bad, chunks_[2].chunk_start_offset, "chunk index differs from the chunk");
}

TEST_F(BagCheckFaults, MessageIndexEntry) {
  mcap::Bytes bad = file_;
  const uint64_t index = chunks_[0].message_index_offsets.at(1);
  bad[index + 9 + 2 + 4 + 8] ^= 0x04;  // first entry's offset
  expect_found(bad, chunks_[0].chunk_start_offset, "channel 1: ");
}

TEST_F(BagCheckFaults, StatisticsCount) {
  mcap::Bytes bad = file_;
  bad[mcap_test::summary_record(bad, mcap::Opcode::kStatistics)] ^= 0x01;  // message_count
  mcap_test::refresh_summary_crc(bad);
  expect_found(bad, 0, "Statistics (181 messages) differ from the data section (180 messages)");
}

TEST_F(BagCheckFaults, CutFile) {
  const uint64_t cut = chunks_[2].chunk_start_offset + 100;
  expect_found(mcap::Bytes(file_.begin(), file_.begin() + static_cast<long>(cut)),
               chunks_[2].chunk_start_offset,
               "data section ends without Data End (cut file?): 100 bytes unreadable");
}

TEST(BagBadInput, OneLineErrorsNamingTheFile) {
  const std::string missing = mcap_test::scratch_path("missing.mcap");
  const std::string text = mcap_test::scratch_path("text.mcap");
  mcap_test::write_whole(text, mcap::Bytes{'h', 'e', 'l', 'l', 'o', '\n'});
  for (const std::string& path : {missing, text}) {
    std::ostringstream out, err;
    EXPECT_EQ(run_bag_info(path, false, out, err), 2);
    EXPECT_EQ(lines_of(err.str()).size(), 1u);
    EXPECT_EQ(err.str().rfind("pasillo bag: " + path + ": ", 0), 0u) << err.str();
    std::ostringstream e2;
    EXPECT_EQ(run_bag_export(path, "/scan", "jsonl", out, e2), 2);
    EXPECT_EQ(e2.str().rfind("pasillo bag: " + path + ": ", 0), 0u) << e2.str();
    std::ostringstream e3;
    EXPECT_EQ(run_bag_recover(path, "", out, e3), 2);
    EXPECT_EQ(e3.str().rfind("pasillo bag: " + path + ": ", 0), 0u) << e3.str();
  }
  std::ostringstream out, err;
  EXPECT_EQ(run_bag_check(missing, out, err), 2);
  EXPECT_EQ(err.str(), "pasillo bag: " + missing + ": cannot open: No such file or directory\n");
  std::ostringstream out2, err2;
  EXPECT_EQ(run_bag_check(text, out2, err2), 1);
  EXPECT_EQ(out2.str(), text + ": offset 0: not an MCAP file (no magic)\n");
  std::remove(text.c_str());
}

TEST(BagBadInput, UnknownTopicAndTruncatedFile) {
  mcap::McapWriter writer;
  const std::string path = mcap_test::scratch_path("open.mcap");
  ASSERT_EQ(bag_test::write_recording(writer, path, Compression::kLz4, 100, 64 * 1024, false).scans,
            100u);
  ASSERT_TRUE(writer.flush());  // as a recorder killed now leaves it: no summary
  std::ostringstream out, err;
  EXPECT_EQ(run_bag_export(path, "/odom", "jsonl", out, err), 2);
  EXPECT_EQ(err.str(), "pasillo bag: " + path +
                           ": no topic /odom in the recording (topics: /scan, /yaw_cmd)\n");
  std::ostringstream info, info_err;
  ASSERT_EQ(run_bag_info(path, false, info, info_err), 0);
  EXPECT_NE(info.str().find("summary:      none (cut file?)"), std::string::npos) << info.str();
  EXPECT_NE(info.str().find("  /scan  sensor_msgs/msg/LaserScan  100 messages"), std::string::npos)
      << info.str();
  std::ostringstream exported, export_err;
  EXPECT_EQ(run_bag_export(path, "/scan", "jsonl", exported, export_err), 0);
  EXPECT_EQ(lines_of(exported.str()).size(), 100u);
  EXPECT_EQ(lines_of(export_err.str()).size(), 1u) << export_err.str();
  writer.close();
  std::remove(path.c_str());
}

TEST(BagBadInput, UndecodableMessageReported) {
  const std::string path = mcap_test::scratch_path("garbage.mcap");
  mcap::McapWriter writer;
  mcap::WriterOptions options;
  options.overwrite = true;
  ASSERT_TRUE(writer.open(path, options));
  const uint16_t schema = writer.add_schema("sensor_msgs/msg/LaserScan", "ros2msg", "");
  const uint16_t channel = writer.add_channel(schema, "/scan", "cdr");
  const mcap::Bytes good =
      bag_test::cdr_of<sensor_msgs::msg::LaserScanPubSubType>(bag_test::scan_message(0));
  const mcap::Bytes bad{0x00, 0x01, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0x7F};
  ASSERT_TRUE(writer.write(channel, 0, 1, 1, good.data(), good.size()));
  ASSERT_TRUE(writer.write(channel, 1, 2, 2, bad.data(), bad.size()));
  ASSERT_TRUE(writer.close());
  std::ostringstream out, err;
  EXPECT_EQ(run_bag_export(path, "/scan", "jsonl", out, err), 1);
  EXPECT_EQ(lines_of(out.str()).size(), 1u);
  ASSERT_EQ(lines_of(err.str()).size(), 1u) << err.str();
  EXPECT_NE(err.str().find(path + ": offset "), std::string::npos);
  EXPECT_NE(err.str().find("message 1 on /scan does not decode"), std::string::npos) << err.str();
  std::remove(path.c_str());
}

}  // namespace
}  // namespace cli
}  // namespace pasillo
