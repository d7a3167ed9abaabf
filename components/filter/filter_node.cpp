// FilterNode: one median filter call per received scan (see filter_node.hpp).
#include "components/filter/filter_node.hpp"

#include <chrono>
#include "components/common/config/config.hpp"

#include "components/common/dds/conversions.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace filter {

FilterNode::FilterNode(const core::MedianFilterConfig& config, const dds::NodeOptions& options,
                       std::shared_ptr<spdlog::logger> logger, const std::string& config_file,
                       const diagnostics::ScanConsumerDiagnosticsConfig& diagnostics)
    : config_(config), log_(std::move(logger)) {
  ranges_.resize(core::kMaxScanReadings);
  node_ = std::make_unique<dds::Node>(options);
  diagnostics_ = std::make_unique<diagnostics::ScanConsumerDiagnostics>(
      *node_, diagnostics::node_name_of(options), diagnostics, [this] {
        return diagnostics::ScanConsumerDiagnostics::Counts{
            received_.load(), reader_ != nullptr ? reader_->lost() : 0, invalid_.load()};
      });
  writer_ = node_->make_writer<dds::ScanFilteredTopic>();
  params::ParamServerOptions served;
  served.node = "filter";
  served.table = &config::kFilterFileParams;
  served.yaml_file = config_file;
  // The file's table (median.*, diagnostics.*) over the file's struct; the thresholds are
  // read at start.
  served.read_only = {{"diagnostics.", "the thresholds are read at start (restart)"}};
  params::ParamHooks<config::FilterSettings> hooks;
  hooks.validate = [](const config::FilterSettings& c) { return c.median.validate(); };
  hooks.apply = [this](const config::FilterSettings& next) {
    std::lock_guard<std::mutex> lock(mutex_);  // on_scan holds it: between two scans
    config_ = next.median;
    log_->info("config_applied half_window={}", config_.half_window);
  };
  try {
    params_ = std::make_unique<params::ParamServer>(
        *node_, served, config::FilterSettings{config_, diagnostics}, hooks, log_);
  } catch (const dds::DdsError& e) {  // e.g. permissions issued before rt/param_*
    log_->warn("params_unavailable error={}", e.what());
  }
  reader_ = node_->make_reader<dds::ScanTopic>(
      [this](const sensor_msgs::msg::LaserScan& msg, const eprosima::fastdds::dds::SampleInfo&) {
        on_scan(msg);
      });
  diagnostics_->start();
  log_->info("started domain={} half_window={} in={} out={}", node_->domain_id(),
             config_.half_window, dds::ScanTopic::name, dds::ScanFilteredTopic::name);
}

FilterNode::~FilterNode() {
  const uint64_t lost = reader_ != nullptr ? reader_->lost() : 0;
  diagnostics_.reset();
  node_.reset();
  log_->info("stopped received={} published={} invalid={} write_failed={} lost={}",
             received_.load(), published_.load(), invalid_.load(), write_failed_.load(), lost);
}

FilterCounters FilterNode::counters() const {
  return FilterCounters{received_.load(), published_.load(), invalid_.load(), write_failed_.load(),
                        reader_ != nullptr ? reader_->lost() : 0};
}

void FilterNode::reject(const char* reason, const sensor_msgs::msg::LaserScan& msg) {
  const uint64_t n = ++invalid_;
  // The first ten rejections, then one in a hundred: a bad stream cannot flood the log.
  if (n <= 10 || n % 100 == 0) {
    log_->warn("scan_rejected reason={} readings={} frame={} invalid_total={}", reason,
               msg.ranges().size(), msg.header().frame_id(), n);
  }
}

void FilterNode::on_scan(const sensor_msgs::msg::LaserScan& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto start = std::chrono::steady_clock::now();
  ++received_;
  diagnostics_->on_scan();
  core::ScanView view{};
  const dds::ScanCheck check = dds::to_scan_view(msg, &view);
  if (check != dds::ScanCheck::kOk) {
    reject(dds::scan_check_name(check), msg);
    return;
  }
  const core::Status status =
      core::median_filter(view, config_, ranges_.data(), ranges_.size(), nullptr);
  if (status != core::Status::kOk) {
    reject(core::status_name(status), msg);
    return;
  }
  out_ = msg;
  core::ScanView filtered = view;
  filtered.range_m = ranges_.data();
  dds::to_laser_scan(filtered, &out_);
  // Same angles as the input, bit for bit (to_laser_scan recomputes angle_max).
  out_.angle_max(msg.angle_max());
  diagnostics_->record_compute(
      static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                std::chrono::steady_clock::now() - start)
                                .count()));
  if (writer_->write(out_)) {
    ++published_;
  } else {
    const uint64_t n = ++write_failed_;
    if (n <= 10 || n % 100 == 0)
      log_->warn("write_failed topic={} total={}", dds::ScanFilteredTopic::name, n);
  }
}

}  // namespace filter
}  // namespace pasillo
