// libFuzzer target: any bytes (plain text or gzip) as a recorded laser log
// (BreezySLAM .dat, CARMEN FLASER/ROBOTLASER1, CSV), read by ScanLogReader and
// run through the core pipeline as `pasillo nav offline` does. open() and next()
// must give scans that hold the reader's contract (1..kMaxScanReadings readings,
// finite stamp and angles, ranges >= 0 or REP-117 +inf/NaN) or one-line errors
// naming the file; the pipeline then steers with a finite yaw or rejects the scan
// with a status, without a sanitizer report.
#include <stddef.h>
#include <stdint.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "components/common/scan_log.hpp"
#include "core/nav/scan_pipeline.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace core = pasillo::core;
namespace logs = pasillo::logs;

namespace {

constexpr size_t kMaxScansPerInput = 8;  // keeps one input fast

void check_scan(const logs::LoggedScan& s) {
  PASILLO_FUZZ_CHECK(!s.range_m.empty() && s.range_m.size() <= core::kMaxScanReadings);
  PASILLO_FUZZ_CHECK(std::isfinite(s.stamp_s));
  PASILLO_FUZZ_CHECK(std::isfinite(s.angle_min_rad) && std::isfinite(s.angle_increment_rad));
  PASILLO_FUZZ_CHECK(std::isfinite(s.range_min_m) && std::isfinite(s.range_max_m));
  for (const float r : s.range_m) PASILLO_FUZZ_CHECK(std::isnan(r) || r >= 0.0f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static auto* workspace = new core::NavigatorWorkspace();
  static std::vector<float> filtered(core::kMaxScanReadings);
  const std::string path = pasillo::fuzz::write_input(data, size, "scans.log");
  std::string error;
  std::unique_ptr<logs::ScanLogReader> reader =
      logs::ScanLogReader::open(path, logs::LogOptions{}, &error);
  if (!reader) {
    pasillo::fuzz::check_one_line_error(error, path);
    return 0;
  }
  core::ScanPipeline pipeline(core::PipelineConfig{}, workspace->nd, &workspace->potential);
  logs::LoggedScan scan;
  size_t scans = 0;
  while (scans < kMaxScansPerInput && reader->next(&scan, &error)) {
    check_scan(scan);
    core::NavResult result{};
    const core::Status status = pipeline.step(scan.view(), core::seconds_to_ms(scan.stamp_s),
                                              filtered.data(), filtered.size(), &result);
    if (status == core::Status::kOk) PASILLO_FUZZ_CHECK(std::isfinite(result.yaw_rad));
    ++scans;
  }
  if (!error.empty()) pasillo::fuzz::check_one_line_error(error, path);
  return 0;
}
