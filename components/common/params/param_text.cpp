// Parameters as text (see param_text.hpp).
#include "components/common/params/param_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace pasillo {
namespace params {
namespace {

uint64_t storage_max(const core::ParamEntry& e) {
  return e.size >= 8 ? UINT64_MAX : ((uint64_t{1} << (8u * e.size)) - 1u);
}

void store_integer(uint8_t* member, uint8_t size, uint64_t value) {
  switch (size) {
    case 1: {
      const uint8_t x = static_cast<uint8_t>(value);
      std::memcpy(member, &x, 1);
      break;
    }
    case 2: {
      const uint16_t x = static_cast<uint16_t>(value);
      std::memcpy(member, &x, 2);
      break;
    }
    case 4: {
      const uint32_t x = static_cast<uint32_t>(value);
      std::memcpy(member, &x, 4);
      break;
    }
    default: std::memcpy(member, &value, 8); break;
  }
}

struct DescribeContext {
  const uint8_t* running;
  const uint8_t* defaults;
  std::vector<ParamInfo>* out;
};

void describe_one(const char* path, const core::ParamEntry& e, size_t offset, void* context) {
  auto* c = static_cast<DescribeContext*>(context);
  ParamInfo info;
  info.key = path;
  info.type = core::param_type_name(e.type);
  info.unit = e.unit;
  info.range = range_text(e);
  info.default_value = value_text(e, c->defaults + offset);
  info.value = value_text(e, c->running + offset);
  info.doc = e.doc;
  info.read_only = e.type == core::ParamType::kText;
  c->out->push_back(info);
}

}  // namespace

std::string value_text(const core::ParamEntry& entry, const void* member) {
  if (entry.type == core::ParamType::kText || entry.type == core::ParamType::kGroup) return "";
  core::ParamValue value{};
  core::param_load(entry, member, &value);
  char text[64];
  const size_t n = core::param_format_value(entry, value, text, sizeof text);
  return std::string(text, n);
}

std::string range_text(const core::ParamEntry& entry) {
  char range[160];
  const size_t n = core::param_format_range(entry, range, sizeof range);
  std::string s(range, n);
  if (entry.special[0] != '\0' && s.find(entry.special) == std::string::npos) {
    s += std::string("; ") + entry.special;
  }
  return s;
}

std::string range_reason(const core::ParamEntry& e) {
  if (e.type == core::ParamType::kEnum) {
    std::string s = "must be one of ";
    for (uint8_t i = 0; i < e.choice_count; ++i)
      s += (i > 0 ? ", " : "") + std::string(e.choices[i].name);
    return s;
  }
  if (e.type == core::ParamType::kBool) return "must be true or false";
  std::string s = "must be in " + range_text(e);
  if (e.unit[0] != '\0') s += std::string(" ") + e.unit;
  return s;
}

bool parse_value(const core::ParamEntry& e, const std::string& text, void* member_ptr,
                 std::string* reason) {
  uint8_t* member = static_cast<uint8_t*>(member_ptr);
  const std::string got = ", got '" + text + "'";
  switch (e.type) {
    case core::ParamType::kText:
    case core::ParamType::kGroup: *reason = "not a value of its own"; return false;
    case core::ParamType::kBool: {
      bool value = false;
      if (text == "true") {
        value = true;
      } else if (text != "false") {
        *reason = "expected true or false" + got;
        return false;
      }
      std::memcpy(member, &value, sizeof value);
      return true;
    }
    case core::ParamType::kEnum:
      for (uint8_t i = 0; i < e.choice_count; ++i) {
        if (text == e.choices[i].name) {
          store_integer(member, e.size, e.choices[i].value);
          return true;
        }
      }
      *reason = range_reason(e) + got;
      return false;
    case core::ParamType::kFloat:
    case core::ParamType::kDouble: {
      errno = 0;
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || text[0] == ' ' || errno != 0 || *end != '\0' || !std::isfinite(value)) {
        *reason = "expected a number, " + range_reason(e) + got;
        return false;
      }
      if (e.type == core::ParamType::kDouble) {
        std::memcpy(member, &value, sizeof value);
      } else {
        const float f = static_cast<float>(value);
        std::memcpy(member, &f, sizeof f);
      }
      return true;
    }
    default: {
      errno = 0;
      char* end = nullptr;
      const unsigned long long value = std::strtoull(text.c_str(), &end, 0);
      if (text.empty() || text[0] == '-' || text[0] == '+' || text[0] == ' ' || errno != 0 ||
          *end != '\0' || value > storage_max(e)) {
        *reason = "expected an integer, " + range_reason(e) + got;
        return false;
      }
      store_integer(member, e.size, value);
      return true;
    }
  }
}

std::vector<ParamInfo> describe_all(const core::ParamTable& table, const void* running,
                                    const void* defaults) {
  std::vector<ParamInfo> out;
  DescribeContext context{static_cast<const uint8_t*>(running),
                          static_cast<const uint8_t*>(defaults), &out};
  core::params_visit(table, describe_one, &context);
  return out;
}

}  // namespace params
}  // namespace pasillo
