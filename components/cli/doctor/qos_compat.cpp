// Request/offered checks of one writer against one reader (DDS 1.4, 2.2.3), as Fast
// DDS 2.9 applies them when it matches endpoints.
#include "components/cli/doctor/qos_compat.hpp"

#include <fnmatch.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pasillo {
namespace doctor {

const char* durability_name(int kind) {
  static const char* const names[] = {"VOLATILE", "TRANSIENT_LOCAL", "TRANSIENT", "PERSISTENT"};
  return kind >= 0 && kind < 4 ? names[kind] : "?";
}

const char* liveliness_name(int kind) {
  static const char* const names[] = {"AUTOMATIC", "MANUAL_BY_PARTICIPANT", "MANUAL_BY_TOPIC"};
  return kind >= 0 && kind < 3 ? names[kind] : "?";
}

namespace {

std::string seconds(double s) {
  if (std::isinf(s)) return "infinite";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g s", s);
  return buf;
}

std::string join(const std::vector<std::string>& names) {
  if (names.empty()) return "(default)";
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ",") + name;
  return out;
}

// Partitions match when one name (or pattern) of one side matches one of the other;
// no partition is the default partition "".
bool partitions_match(std::vector<std::string> a, std::vector<std::string> b) {
  if (a.empty()) a.push_back("");
  if (b.empty()) b.push_back("");
  for (const std::string& x : a) {
    for (const std::string& y : b) {
      if (x == y || fnmatch(x.c_str(), y.c_str(), 0) == 0 ||
          fnmatch(y.c_str(), x.c_str(), 0) == 0) {
        return true;
      }
    }
  }
  return false;
}

// The writer uses its first representation; the reader accepts any of its list.
bool representation_match(const std::vector<int>& writer, const std::vector<int>& reader) {
  const int offered = writer.empty() ? 0 : writer.front();
  if (reader.empty()) return offered == 0;
  return std::find(reader.begin(), reader.end(), offered) != reader.end();
}

}  // namespace

std::vector<QosMismatch> incompatible_policies(const EndpointRecord& writer,
                                               const EndpointRecord& reader) {
  const EndpointQos& w = writer.qos;
  const EndpointQos& r = reader.qos;
  std::vector<QosMismatch> out;
  if (writer.type != reader.type) {
    out.push_back({"type", "writer type " + writer.type + ", reader type " + reader.type});
  }
  if (r.reliable && !w.reliable) {
    out.push_back({"reliability", "writer BEST_EFFORT, reader RELIABLE"});
  }
  if (w.durability < r.durability) {
    out.push_back({"durability", std::string("writer ") + durability_name(w.durability) +
                                     ", reader " + durability_name(r.durability)});
  }
  if (w.exclusive != r.exclusive) {
    out.push_back({"ownership", std::string("writer ") + (w.exclusive ? "EXCLUSIVE" : "SHARED") +
                                    ", reader " + (r.exclusive ? "EXCLUSIVE" : "SHARED")});
  }
  if (w.deadline_s > r.deadline_s) {
    out.push_back({"deadline", "writer period " + seconds(w.deadline_s) + ", reader period " +
                                   seconds(r.deadline_s)});
  }
  if (w.liveliness < r.liveliness || w.lease_s > r.lease_s) {
    out.push_back({"liveliness", std::string("writer ") + liveliness_name(w.liveliness) +
                                     " lease " + seconds(w.lease_s) + ", reader " +
                                     liveliness_name(r.liveliness) + " lease " +
                                     seconds(r.lease_s)});
  }
  if (w.destination_order < r.destination_order) {
    out.push_back(
        {"destination_order", "writer BY_RECEPTION_TIMESTAMP, reader BY_SOURCE_TIMESTAMP"});
  }
  if (!partitions_match(w.partitions, r.partitions)) {
    out.push_back({"partition",
                   "writer partitions " + join(w.partitions) + ", reader " + join(r.partitions)});
  }
  if (!representation_match(w.representations, r.representations)) {
    out.push_back(
        {"data_representation", "the reader does not accept the writer's representation"});
  }
  return out;
}

}  // namespace doctor
}  // namespace pasillo
