// DiagnosticsUpdater (see updater.hpp).
#include "components/common/diagnostics/updater.hpp"

#include <exception>
#include <utility>

namespace pasillo {
namespace diagnostics {

DiagnosticsUpdater::DiagnosticsUpdater(std::string node_name, std::string hardware_id,
                                       double period_s)
    : node_name_(std::move(node_name)), hardware_id_(std::move(hardware_id)), period_s_(period_s) {}

void DiagnosticsUpdater::add(const std::string& what, Task task) {
  tasks_.push_back(Entry{node_name_ + ": " + what, std::move(task)});
}

void DiagnosticsUpdater::set_hardware_id(const std::string& hardware_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  hardware_id_ = hardware_id;
}

bool DiagnosticsUpdater::update(double now_s, diagnostic_msgs::msg::DiagnosticArray* array) {
  std::string hardware_id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    hardware_id = hardware_id_;
  }
  array->status().resize(tasks_.size());
  bool changed = false;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    diagnostic_msgs::msg::DiagnosticStatus& s = array->status()[i];
    s.name(tasks_[i].name);
    s.hardware_id(hardware_id);
    StatusBuilder builder(&s);
    try {
      tasks_[i].task(builder);
    } catch (const std::exception& e) {
      builder.summary(Level::kError, std::string("diagnostics task failed: ") + e.what());
    }
    if (s.level() != tasks_[i].published_level) changed = true;
  }
  const bool due = !published_once_ || changed || now_s - last_publish_s_ >= period_s_ * 0.999;
  if (!due) return false;
  published_once_ = true;
  last_publish_s_ = now_s;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    tasks_[i].published_level = array->status()[i].level();
  }
  return true;
}

}  // namespace diagnostics
}  // namespace pasillo
