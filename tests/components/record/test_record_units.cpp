// The recorder's pieces without DDS traffic: the .msg texts generated from idl/
// (ROS 2's own fields and types for builtin_interfaces/Time, std_msgs/Header and
// sensor_msgs/LaserScan; every pasillo type field for field against its IDL;
// rosbag2's dependency layout), ROS <-> DDS names, the offered QoS YAML and the
// recording file names.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "components/cli/record/qos_yaml.hpp"
#include "components/cli/record/recording_files.hpp"
#include "components/common/dds/msg_definitions.hpp"
#include "components/common/dds/raw_cdr_type.hpp"
#include "components/common/dds/ros_names.hpp"

namespace pasillo {
namespace {

using Fields = std::vector<std::pair<std::string, std::string>>;  // type, name

// The fields of a .msg text: comments, blank lines and constants left out.
Fields msg_fields(const std::string& text) {
  Fields fields;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type, name;
    if (!(words >> type >> name) || name.find('=') != std::string::npos) continue;
    fields.emplace_back(type, name);
  }
  return fields;
}

std::string own_text(const std::string& ros_type) {
  const dds::MsgDefinition* d = dds::find_msg_definition(ros_type);
  return d == nullptr ? "" : d->text;
}

TEST(MsgDefinitions, RosBuiltinTypesHaveRos2sFields) {
  // From ros2/rcl_interfaces builtin_interfaces/msg/Time.msg and ros2/common_interfaces.
  EXPECT_EQ(msg_fields(own_text("builtin_interfaces/msg/Time")),
            (Fields{{"int32", "sec"}, {"uint32", "nanosec"}}));
  EXPECT_EQ(msg_fields(own_text("std_msgs/msg/Header")),
            (Fields{{"builtin_interfaces/Time", "stamp"}, {"string", "frame_id"}}));
  EXPECT_EQ(msg_fields(own_text("sensor_msgs/msg/LaserScan")),
            (Fields{{"std_msgs/Header", "header"},
                    {"float32", "angle_min"},
                    {"float32", "angle_max"},
                    {"float32", "angle_increment"},
                    {"float32", "time_increment"},
                    {"float32", "scan_time"},
                    {"float32", "range_min"},
                    {"float32", "range_max"},
                    {"float32[]", "ranges"},
                    {"float32[]", "intensities"}}));
  // ros2/common_interfaces geometry_msgs and ros2/geometry2 tf2_msgs (rt/tf_static).
  EXPECT_EQ(msg_fields(own_text("geometry_msgs/msg/Vector3")),
            (Fields{{"float64", "x"}, {"float64", "y"}, {"float64", "z"}}));
  EXPECT_EQ(msg_fields(own_text("geometry_msgs/msg/Quaternion")),
            (Fields{{"float64", "x"}, {"float64", "y"}, {"float64", "z"}, {"float64", "w"}}));
  EXPECT_NE(own_text("geometry_msgs/msg/Quaternion").find("float64 w 1"), std::string::npos)
      << "ROS's default: the identity";
  EXPECT_EQ(
      msg_fields(own_text("geometry_msgs/msg/Transform")),
      (Fields{{"geometry_msgs/Vector3", "translation"}, {"geometry_msgs/Quaternion", "rotation"}}));
  EXPECT_EQ(msg_fields(own_text("geometry_msgs/msg/TransformStamped")),
            (Fields{{"std_msgs/Header", "header"},
                    {"string", "child_frame_id"},
                    {"geometry_msgs/Transform", "transform"}}));
  EXPECT_EQ(msg_fields(own_text("tf2_msgs/msg/TFMessage")),
            (Fields{{"geometry_msgs/TransformStamped[]", "transforms"}}));
}

TEST(MsgDefinitions, LaserScanCarriesItsDependenciesAsRosbag2Does) {
  const dds::MsgDefinition* d = dds::find_msg_definition("sensor_msgs/msg/LaserScan");
  ASSERT_NE(d, nullptr);
  const std::string rule = std::string(80, '=');
  const std::string full = d->full;
  EXPECT_EQ(full.rfind(d->text, 0), 0u) << "the type's own text comes first";
  const std::size_t header = full.find("\n" + rule + "\nMSG: std_msgs/Header\n");
  const std::size_t time = full.find("\n" + rule + "\nMSG: builtin_interfaces/Time\n");
  ASSERT_NE(header, std::string::npos) << full;
  ASSERT_NE(time, std::string::npos) << full;
  EXPECT_LT(header, time);
  EXPECT_EQ(full.find("MSG:", time + rule.size() + 8), std::string::npos) << "each dependency once";
}

// The IDL members of struct `name` in `idl` (independent of the generator): type, name.
Fields idl_members(const std::string& idl, const std::string& name) {
  std::ifstream in(std::string(PASILLO_SOURCE_DIR) + "/idl/" + idl);
  std::string line;
  bool inside = false;
  Fields members;
  const std::regex member(R"(^\s*(sequence<\s*[\w:]+\s*>|[\w:]+)\s+(\w+)\s*;)");
  while (std::getline(in, line)) {
    if (std::regex_search(line, std::regex("struct\\s+" + name + "\\s*\\{"))) inside = true;
    if (!inside) continue;
    if (line.find("};") != std::string::npos) break;
    std::smatch m;
    if (std::regex_search(line, m, member)) members.emplace_back(m[1], m[2]);
  }
  return members;
}

// The .msg spelling expected for an IDL member type.
std::string expected_msg_type(std::string idl) {
  std::string suffix;
  const std::regex sequence(R"(sequence<\s*([\w:]+)\s*>)");
  std::smatch m;
  if (std::regex_match(idl, m, sequence)) {
    idl = m[1];
    suffix = "[]";
  }
  const std::vector<std::pair<std::string, std::string>> primitives = {
      {"boolean", "bool"},  {"octet", "byte"},    {"float", "float32"}, {"double", "float64"},
      {"string", "string"}, {"uint8", "uint8"},   {"int8", "int8"},     {"uint16", "uint16"},
      {"int16", "int16"},   {"uint32", "uint32"}, {"int32", "int32"},   {"uint64", "uint64"},
      {"int64", "int64"}};
  for (const auto& [from, to] : primitives) {
    if (idl == from) return to + suffix;
  }
  const std::regex nested(R"((\w+)::msg::(\w+))");
  if (std::regex_match(idl, m, nested)) return std::string(m[1]) + "/" + std::string(m[2]) + suffix;
  return "?" + idl;
}

TEST(MsgDefinitions, EveryPasilloTypeMatchesItsIdl) {
  const std::vector<std::pair<std::string, std::string>> types = {
      {"Point2", "Point2"},
      {"YawCommand", "YawCommand"},
      {"NavGap", "NavGap"},
      {"PotentialGrid", "PotentialGrid"},
      {"NavTelemetry", "NavTelemetry"},
      {"NavigatorSelect", "NavigatorSelect"},
      {"LaserCommand", "LaserCommand"},
      {"LaserState", "LaserState"},
      {"FirmwareTelemetry", "FirmwareTelemetry"},
      {"LinkStatus", "LinkStatus"},
      {"SimState", "SimState"},
      {"SimWorld", "SimSegment"},
      {"SimWorld", "SimCircle"},
      {"SimWorld", "SimWorld"}};
  for (const auto& [file, type] : types) {
    SCOPED_TRACE(type);
    const Fields members = idl_members("pasillo/msg/" + file + ".idl", type);
    ASSERT_FALSE(members.empty());
    Fields expected;
    for (const auto& [idl_type, name] : members)
      expected.emplace_back(expected_msg_type(idl_type), name);
    EXPECT_EQ(msg_fields(own_text("pasillo/msg/" + type)), expected);
  }
}

TEST(MsgDefinitions, ConstantsComeFromTheConstantsModule) {
  const std::string text = own_text("pasillo/msg/LaserCommand");
  EXPECT_NE(text.find("uint8 INIT=1"), std::string::npos) << text;
  EXPECT_NE(text.find("uint8 STOP=3"), std::string::npos) << text;
}

TEST(MsgDefinitions, GeneratedMsgFilesExistForTheRosPackage) {
  std::ifstream in(std::string(PASILLO_MSG_DIR) + "/pasillo/msg/YawCommand.msg");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), own_text("pasillo/msg/YawCommand"));
}

TEST(RosNames, TopicsAndTypes) {
  EXPECT_EQ(dds::ros_topic_name("rt/scan"), "/scan");
  EXPECT_EQ(dds::ros_topic_name("other"), "other");
  EXPECT_EQ(dds::dds_topic_name("/scan"), "rt/scan");
  EXPECT_EQ(dds::dds_topic_name("rt/scan"), "rt/scan");
  EXPECT_EQ(dds::ros_type_name("sensor_msgs::msg::dds_::LaserScan_"), "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(dds::ros_type_name("Plain"), "");
  EXPECT_EQ(dds::ros_type_name("a::msg::dds_::_"), "");
  EXPECT_EQ(dds::dds_type_name("pasillo/msg/YawCommand"), "pasillo::msg::dds_::YawCommand_");
  EXPECT_EQ(dds::dds_type_name("nope"), "");
}

TEST(RawCdrType, BytesInBytesOut) {
  dds::RawCdrType type("acme::msg::dds_::Thing_");
  EXPECT_EQ(type.getName(), std::string("acme::msg::dds_::Thing_"));
  dds::RawCdrSample in;
  in.bytes = {0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4, 5};
  EXPECT_EQ(type.getSerializedSizeProvider(&in)(), 9u);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(16);
  ASSERT_TRUE(type.serialize(&in, &payload));
  EXPECT_EQ(payload.length, 9u);
  EXPECT_EQ(payload.encapsulation, CDR_LE);
  auto* out = static_cast<dds::RawCdrSample*>(type.createData());
  ASSERT_TRUE(type.deserialize(&payload, out));
  EXPECT_EQ(out->bytes, in.bytes);  // the encapsulation header kept
  type.deleteData(out);
  eprosima::fastrtps::rtps::SerializedPayload_t small(4);
  EXPECT_FALSE(type.serialize(&in, &small)) << "larger than the payload";
  dds::RawCdrSample short_sample;
  short_sample.bytes = {0, 1};
  EXPECT_FALSE(type.serialize(&short_sample, &payload)) << "no encapsulation header";
}

TEST(OfferedQosYaml, Rosbag2LayoutAndBack) {
  eprosima::fastdds::dds::WriterQos qos;
  qos.m_reliability.kind = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.m_durability.kind = eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.m_deadline.period = eprosima::fastrtps::Duration_t(0, 300000000u);
  const std::string yaml = cli::offered_qos_yaml({cli::offered_qos(qos)});
  EXPECT_EQ(yaml,
            "- history: 3\n  depth: 0\n  reliability: 2\n  durability: 1\n"
            "  deadline:\n    sec: 0\n    nsec: 300000000\n"
            "  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  liveliness: 1\n"
            "  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  avoid_ros_namespace_conventions: false\n");
  const std::vector<cli::OfferedQos> back = cli::parse_offered_qos_yaml(yaml);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].reliability, cli::kBestEffort);
  EXPECT_EQ(back[0].durability, cli::kTransientLocal);
  EXPECT_EQ(back[0].deadline.nsec, 300000000u);
  EXPECT_TRUE(cli::parse_offered_qos_yaml("{not: a list").empty());
  const auto writer = cli::writer_qos(back[0], 10);
  EXPECT_EQ(writer.lifespan().duration, eprosima::fastrtps::c_TimeInfinite);
  EXPECT_EQ(writer.deadline().period, eprosima::fastrtps::Duration_t(0, 300000000u));
  EXPECT_EQ(writer.reliability().kind, eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS);
}

class RecordingFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "recording-files-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    ASSERT_EQ(std::system(("rm -rf '" + dir_ + "' && mkdir -p '" + dir_ + "'").c_str()), 0);
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  void touch(const std::string& name) { std::ofstream(dir_ + "/" + name) << "x"; }
  std::string dir_;
};

TEST_F(RecordingFilesTest, PlainSplitAndRestartedNames) {
  cli::RecordingFiles plain(dir_ + "/flight.mcap", false, 0);
  EXPECT_EQ(plain.next(), dir_ + "/flight.mcap");
  cli::RecordingFiles split(dir_ + "/flight", true, 0);
  EXPECT_EQ(split.next(), dir_ + "/flight_1.mcap");
  EXPECT_EQ(split.next(), dir_ + "/flight_2.mcap");
  touch("flight.mcap");
  cli::RecordingFiles restarted(dir_ + "/flight.mcap", false, 0);
  EXPECT_EQ(restarted.next(), dir_ + "/flight-2.mcap");
  touch("flight-2.mcap");
  cli::RecordingFiles again(dir_ + "/flight.mcap", true, 0);
  EXPECT_EQ(again.next(), dir_ + "/flight-3_1.mcap");
}

TEST_F(RecordingFilesTest, AFolderGetsTheDefaultTimestampedName) {
  cli::RecordingFiles files(dir_, false, 0);
  const std::string path = files.next();
  EXPECT_EQ(path.rfind(dir_ + "/pasillo_", 0), 0u) << path;
  EXPECT_EQ(path.size(), (dir_ + "/pasillo_YYYYMMDD-HHMMSS.mcap").size()) << path;
  EXPECT_EQ(files.folder(), dir_);
  EXPECT_GT(cli::free_megabytes(dir_), 0.0);
}

}  // namespace
}  // namespace pasillo
