// Wire compatibility of the ROS 2 .msg files with what our writers send: for every topic of
// the table, a sample with a distinct value in every field (made by walking the .msg
// fields, nested types and sequences included) goes into the generated type (JSON, by
// field name), is serialised by fastddsgen's type support (what a pasillo writer puts on
// the wire), and the CDR bytes are decoded again by walking the .msg fields only, as a ROS
// 2 reader built from those .msg files would: every value comes back and every byte is used.
// The .msg files are the shipped ones: the ROS 2 package's for pasillo's types
// (build/idl/ros2/pasillo/msg), build/idl/msg for ROS's own. The .msg reader is this test's.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/cli/live/topic_json.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace {

using nlohmann::ordered_json;

// One field of a .msg: `type[array] name [default]` (constants are not on the wire).
struct MsgField {
  std::string type;       // "float32", "string", "pkg/Type"
  std::string name;       // field name
  bool array = false;     // [], [N] or [<=N]
  bool fixed = false;     // [N]: N elements, no length on the wire
  std::size_t bound = 0;  // N of [N] or [<=N], 0 when unbounded
};

std::string msg_path(const std::string& pkg, const std::string& type) {
  if (pkg == "pasillo") return std::string(PASILLO_ROS2_PACKAGE_DIR) + "/msg/" + type + ".msg";
  return std::string(PASILLO_MSG_DIR) + "/" + pkg + "/msg/" + type + ".msg";
}

// The fields of a .msg text of package pkg.
std::vector<MsgField> parse_msg(const std::string& pkg, std::istream& in) {
  const std::regex field(R"(^\s*([A-Za-z0-9_/]+)(<=\d+)?(\[(<=)?(\d*)\])?\s+([a-z0-9_]+)(\s.*)?$)");
  std::vector<MsgField> out;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line.find('=') != std::string::npos && line.find("<=") == std::string::npos) continue;
    std::smatch m;
    if (!std::regex_match(line, m, field)) throw std::runtime_error(pkg + ": cannot read " + line);
    MsgField f;
    f.type = m[1].str();
    if (f.type.find('/') == std::string::npos &&
        std::isupper(static_cast<unsigned char>(f.type[0]))) {
      f.type = pkg + "/" + f.type;  // a type of the same package
    }
    f.name = m[6].str();
    f.array = m[3].matched;
    f.fixed = f.array && !m[4].matched && !m[5].str().empty();
    f.bound = m[5].str().empty() ? 0 : std::stoul(m[5].str());
    out.push_back(f);
  }
  return out;
}

std::map<std::string, std::vector<MsgField>>& definitions() {
  static std::map<std::string, std::vector<MsgField>> cache;
  return cache;
}

// The fields of pkg/Type, read from its .msg file (cached).
const std::vector<MsgField>& fields_of(const std::string& full) {
  auto it = definitions().find(full);
  if (it != definitions().end()) return it->second;
  const std::size_t slash = full.find('/');
  const std::string pkg = full.substr(0, slash);
  std::ifstream in(msg_path(pkg, full.substr(slash + 1)));
  if (!in) throw std::runtime_error("no .msg for " + full);
  return definitions().emplace(full, parse_msg(pkg, in)).first->second;
}

bool is_struct(const std::string& type) {
  return type.find('/') != std::string::npos;
}

// A distinct value for a field of a primitive type (counter moves on each use).
ordered_json sample_value(const std::string& type, int* counter) {
  const int k = ++*counter;
  if (type == "bool") return k % 2 == 0;
  if (type == "string") return "s" + std::to_string(k);
  if (type == "float32" || type == "float64") return k + 0.5;
  if (type == "int8" || type == "int16" || type == "int32" || type == "int64") return -k;
  return k % 200;  // byte, char, uint8 ... uint64
}

ordered_json sample_of(const std::string& full, int* counter);

ordered_json sample_field(const MsgField& f, int* counter) {
  auto one = [&] {
    return is_struct(f.type) ? sample_of(f.type, counter) : sample_value(f.type, counter);
  };
  if (!f.array) return one();
  ordered_json list = ordered_json::array();
  const std::size_t n = f.fixed ? f.bound : (f.bound != 0 && f.bound < 2 ? f.bound : 2);
  for (std::size_t i = 0; i < n; ++i) list.push_back(one());
  return list;
}

ordered_json sample_of(const std::string& full, int* counter) {
  ordered_json object = ordered_json::object();
  for (const MsgField& f : fields_of(full)) object[f.name] = sample_field(f, counter);
  return object;
}

// XCDR1 (plain CDR) little-endian reader over the payload after the encapsulation header.
class CdrWalker {
 public:
  CdrWalker(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t offset() const { return at_; }

  ordered_json read_struct(const std::string& full) {
    ordered_json object = ordered_json::object();
    for (const MsgField& f : fields_of(full)) object[f.name] = read_field(f);
    return object;
  }

 private:
  ordered_json read_field(const MsgField& f) {
    if (!f.array) return read_one(f.type);
    const std::size_t n = f.fixed ? f.bound : read_uint(4);
    if (f.bound != 0 && n > f.bound) throw std::runtime_error(f.name + ": beyond its bound");
    ordered_json list = ordered_json::array();
    for (std::size_t i = 0; i < n; ++i) list.push_back(read_one(f.type));
    return list;
  }
  ordered_json read_one(const std::string& type) {
    if (is_struct(type)) return read_struct(type);
    if (type == "string") {
      const std::size_t n = read_uint(4);
      need(n);
      if (n == 0 || data_[at_ + n - 1] != 0) throw std::runtime_error("string without its NUL");
      std::string s(reinterpret_cast<const char*>(data_ + at_), n - 1);
      at_ += n;
      return s;
    }
    if (type == "bool") return read_uint(1) != 0;
    if (type == "float32") {
      const uint32_t bits = static_cast<uint32_t>(read_uint(4));
      float v;
      std::memcpy(&v, &bits, 4);
      return static_cast<double>(v);
    }
    if (type == "float64") {
      const uint64_t bits = read_uint(8);
      double v;
      std::memcpy(&v, &bits, 8);
      return v;
    }
    static const std::map<std::string, std::pair<std::size_t, bool>> ints = {
        {"byte", {1, false}},   {"char", {1, false}}, {"uint8", {1, false}},  {"int8", {1, true}},
        {"uint16", {2, false}}, {"int16", {2, true}}, {"uint32", {4, false}}, {"int32", {4, true}},
        {"uint64", {8, false}}, {"int64", {8, true}}};
    const auto it = ints.find(type);
    if (it == ints.end()) throw std::runtime_error("unknown .msg type " + type);
    const uint64_t raw = read_uint(it->second.first);
    if (!it->second.second) return raw;
    const int shift = static_cast<int>(64 - 8 * it->second.first);
    return static_cast<int64_t>(raw << shift) >> shift;  // sign extension
  }
  // n bytes, aligned to n (CDR: relative to the start of the data), little endian.
  uint64_t read_uint(std::size_t n) {
    at_ = (at_ + n - 1) / n * n;
    need(n);
    uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(data_[at_ + i]) << (8 * i);
    at_ += n;
    return v;
  }
  void need(std::size_t n) const {
    if (at_ + n > size_) throw std::runtime_error("past the end of the sample");
  }

  const uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// "pkg/msg/Type" -> "pkg/Type".
std::string short_name(const std::string& ros_type) {
  return std::regex_replace(ros_type, std::regex("/msg/"), "/");
}

TEST(MsgWire, EveryTopicDecodesByItsMsgFields) {
  int checked = 0;
  for (const dds::TopicInfo& t : dds::kTopics) {
    SCOPED_TRACE(t.name);
    const std::string type = short_name(t.type_name);
    int counter = 0;
    ordered_json sample;
    ASSERT_NO_THROW(sample = sample_of(type, &counter));
    dds::with_topic(t, [&](auto descriptor) {
      using Topic = decltype(descriptor);
      typename Topic::Type msg;
      // By name: a .msg field the IDL lacks is refused here.
      ASSERT_NO_THROW(cli::from_json(nlohmann::json::parse(sample.dump()), &msg));
      typename Topic::PubSubType support;
      eprosima::fastrtps::rtps::SerializedPayload_t payload(
          static_cast<uint32_t>(support.getSerializedSizeProvider(&msg)()));
      ASSERT_TRUE(support.serialize(&msg, &payload));
      ASSERT_GE(payload.length, 4u);
      EXPECT_EQ(payload.data[0], 0x00);  // CDR_LE: plain (XCDR1) little-endian CDR, @final
      EXPECT_EQ(payload.data[1], 0x01);
      CdrWalker walker(payload.data + 4, payload.length - 4);
      ordered_json decoded;
      ASSERT_NO_THROW(decoded = walker.read_struct(type));
      EXPECT_EQ(decoded, sample) << "decoded by the .msg fields:\n"
                                 << decoded.dump() << "\nsent:\n"
                                 << sample.dump();
      // Every byte is a field's: an IDL field the .msg lacks would be left over.
      EXPECT_EQ(walker.offset(), payload.length - 4u)
          << walker.offset() << " of " << payload.length - 4 << " bytes read";
    });
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(dds::kTopics.size()));
}

TEST(MsgWire, TheWalkerNoticesAWrongMsg) {
  // The check above is not vacuous: LaserState read by a .msg without its last field
  // leaves bytes over, and one with a field of another width reads other values.
  pasillo::msg::LaserState msg;
  msg.frames_good(70000);
  msg.device("/dev/ttyACM0");
  msg.error("a longer error text than the device");
  pasillo::msg::LaserStatePubSubType support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      static_cast<uint32_t>(support.getSerializedSizeProvider(&msg)()));
  ASSERT_TRUE(support.serialize(&msg, &payload));
  std::ifstream file(msg_path("pasillo", "LaserState"));
  std::stringstream text;
  text << file.rdbuf();
  const std::string shipped = text.str();
  ASSERT_NE(shipped.find("string error"), std::string::npos);
  std::istringstream short_text(shipped.substr(0, shipped.find("string error")));
  definitions()["test/ShortLaserState"] = parse_msg("pasillo", short_text);
  CdrWalker short_walker(payload.data + 4, payload.length - 4);
  short_walker.read_struct("test/ShortLaserState");
  EXPECT_LT(short_walker.offset(), payload.length - 4u);

  std::string narrow = shipped;
  narrow.replace(narrow.find("uint32 frames_good"), 18, "uint16 frames_good");
  std::istringstream narrow_text(narrow);
  definitions()["test/NarrowLaserState"] = parse_msg("pasillo", narrow_text);
  CdrWalker narrow_walker(payload.data + 4, payload.length - 4);
  ordered_json decoded;
  try {
    decoded = narrow_walker.read_struct("test/NarrowLaserState");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(!decoded.is_object() || decoded["frames_good"] != 70000) << decoded.dump();
}

}  // namespace
}  // namespace pasillo
