// ROS 2 <-> DDS names (see ros_names.hpp).
#include "components/common/dds/ros_names.hpp"

#include <cctype>
#include <vector>

namespace pasillo {
namespace dds {

namespace {

std::vector<std::string> split(const std::string& text, const std::string& separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + separator.size();
  }
}

bool plain_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

}  // namespace

std::string ros_topic_name(const std::string& dds_topic) {
  if (dds_topic.rfind("rt/", 0) == 0) return dds_topic.substr(2);
  return dds_topic;
}

std::string dds_topic_name(const std::string& topic) {
  if (!topic.empty() && topic[0] == '/') return "rt" + topic;
  return topic;
}

std::string ros_type_name(const std::string& dds_type) {
  const std::vector<std::string> parts = split(dds_type, "::");
  if (parts.size() != 4 || parts[2] != "dds_" || parts[3].size() < 2 || parts[3].back() != '_') {
    return "";
  }
  const std::string type = parts[3].substr(0, parts[3].size() - 1);
  if (!plain_name(parts[0]) || !plain_name(parts[1]) || !plain_name(type)) return "";
  return parts[0] + "/" + parts[1] + "/" + type;
}

std::string dds_type_name(const std::string& ros_type) {
  const std::vector<std::string> parts = split(ros_type, "/");
  if (parts.size() != 3) return "";
  for (const std::string& p : parts) {
    if (!plain_name(p)) return "";
  }
  return parts[0] + "::" + parts[1] + "::dds_::" + parts[2] + "_";
}

}  // namespace dds
}  // namespace pasillo
