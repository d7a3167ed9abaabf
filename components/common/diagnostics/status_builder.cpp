// StatusBuilder (see status_builder.hpp).
#include "components/common/diagnostics/status_builder.hpp"

#include <cmath>
#include <cstdio>

namespace pasillo {
namespace diagnostics {

const char* level_name(Level level) {
  switch (level) {
    case Level::kOk: return "OK";
    case Level::kWarn: return "WARN";
    case Level::kError: return "ERROR";
    case Level::kStale: return "STALE";
  }
  return "UNKNOWN";
}

Level worst(Level a, Level b) {
  return static_cast<uint8_t>(a) >= static_cast<uint8_t>(b) ? a : b;
}

StatusBuilder::StatusBuilder(diagnostic_msgs::msg::DiagnosticStatus* status) : status_(status) {
  status_->level(static_cast<uint8_t>(Level::kOk));
  status_->message().clear();
  status_->values().clear();
}

void StatusBuilder::summary(Level level, const std::string& message) {
  status_->level(static_cast<uint8_t>(level));
  status_->message(message);
}

void StatusBuilder::merge(Level level, const std::string& message) {
  const Level now = this->level();
  if (static_cast<uint8_t>(level) > static_cast<uint8_t>(now) || status_->message().empty()) {
    summary(level, message);
  } else if (level == now && level != Level::kOk) {
    status_->message(status_->message() + "; " + message);
  }
}

void StatusBuilder::add(const std::string& key, const std::string& value) {
  diagnostic_msgs::msg::KeyValue kv;
  kv.key(key);
  kv.value(value);
  status_->values().push_back(std::move(kv));
}

void StatusBuilder::add(const std::string& key, double value, int decimals) {
  if (std::isnan(value)) return add(key, std::string("nan"));
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  add(key, std::string(text));
}

void StatusBuilder::add(const std::string& key, uint64_t value) {
  add(key, std::to_string(value));
}

void StatusBuilder::add_bool(const std::string& key, bool value) {
  add(key, std::string(value ? "true" : "false"));
}

}  // namespace diagnostics
}  // namespace pasillo
