// StatusBuilder: what a diagnostics task fills (ROS diagnostic_updater's
// DiagnosticStatusWrapper): a level with its one-line message, merged so the
// worst level wins, and key/values. Writes into a DiagnosticStatus the caller keeps,
// so a task reuses its strings from one update to the next.
#ifndef PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_STATUS_BUILDER_HPP
#define PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_STATUS_BUILDER_HPP

#include <cstdint>
#include <string>

#include "diagnostic_msgs/msg/DiagnosticStatus.h"

namespace pasillo {
namespace diagnostics {

/// Levels of DiagnosticStatus (ROS 2 diagnostic_msgs).
enum class Level : uint8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };
/// "OK", "WARN", "ERROR", "STALE".
const char* level_name(Level level);
/// The worse of two levels (STALE is worse than ERROR, as the ROS aggregator orders them).
Level worst(Level a, Level b);

/// Fills one DiagnosticStatus.
class StatusBuilder {
 public:
  /// Clears `status`' level, message and values (name and hardware id stay).
  explicit StatusBuilder(diagnostic_msgs::msg::DiagnosticStatus* status);
  /// Sets the level and message.
  void summary(Level level, const std::string& message);
  /// Keeps the worse level; the message of the worse one, both joined when equal and not OK.
  void merge(Level level, const std::string& message);
  /// Adds a key/value.
  void add(const std::string& key, const std::string& value);
  /// Adds a number with `decimals` digits after the point.
  void add(const std::string& key, double value, int decimals);
  /// Adds an integer.
  void add(const std::string& key, uint64_t value);
  /// Adds "true"/"false".
  void add_bool(const std::string& key, bool value);
  /// The level so far.
  Level level() const { return static_cast<Level>(status_->level()); }

 private:
  diagnostic_msgs::msg::DiagnosticStatus* status_;
};

}  // namespace diagnostics
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_DIAGNOSTICS_STATUS_BUILDER_HPP
