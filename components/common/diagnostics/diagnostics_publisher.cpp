// DiagnosticsPublisher (see diagnostics_publisher.hpp).
#include "components/common/diagnostics/diagnostics_publisher.hpp"

#include <unistd.h>

#include <chrono>

#include "components/common/dds/conversions.hpp"
#include "components/common/dds/participant_environment.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace diagnostics {

namespace {
double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

DiagnosticsPublisher::DiagnosticsPublisher(dds::Node& node, const std::string& node_name,
                                           const std::string& hardware_id,
                                           const PublisherOptions& options)
    : options_(options), updater_(node_name, hardware_id, options.period_s) {
  writer_ = node.make_writer<dds::DiagnosticsTopic>();
}

DiagnosticsPublisher::~DiagnosticsPublisher() {
  stop();
}

void DiagnosticsPublisher::add(const std::string& what, DiagnosticsUpdater::Task task) {
  updater_.add(what, std::move(task));
}

void DiagnosticsPublisher::start() {
  if (thread_.joinable()) return;
  thread_ = std::thread([this] { run(); });
}

void DiagnosticsPublisher::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void DiagnosticsPublisher::run() {
  const auto check = std::chrono::duration<double>(options_.check_s);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    lock.unlock();
    if (updater_.update(steady_s(), &array_)) {
      array_.header().stamp(dds::now_time());
      if (writer_->write(array_)) ++published_;
    }
    lock.lock();
    wake_.wait_for(lock, check, [this] { return stop_; });
  }
}

std::string node_name_of(const dds::NodeOptions& options) {
  return dds::resolve_identity(options.identity, options.name, dds::process_environment());
}

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

}  // namespace diagnostics
}  // namespace pasillo
