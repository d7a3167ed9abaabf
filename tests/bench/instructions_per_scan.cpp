// Drives the firmware's pipeline (core::ScanPipeline with ND storage only:
// median filter, scan interval, principal axis, the method) over every scan
// of a real log, one call of process_scan() per scan, so that callgrind can
// count the instructions inside it (scripts/count_instructions.sh): a proxy
// for the F28335's budget. An optional second argument picks the method
// (nd by default; potential is the small-memory potential path).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "components/common/scan_log.hpp"
#include "core/nav/scan_pipeline.hpp"

namespace {

namespace core = pasillo::core;

struct Pipeline {
  std::unique_ptr<core::NdWorkspace> workspace = std::make_unique<core::NdWorkspace>();
  std::unique_ptr<core::ScanPipeline> pipeline;
  std::vector<float> filtered = std::vector<float>(core::kMaxScanReadings);
  core::NavResult result{};
};

}  // namespace

// The measured unit: one scan through the on-board chain.
extern "C" __attribute__((noinline)) float pasillo_process_scan(Pipeline* p,
                                                                const core::ScanView* scan,
                                                                int64_t stamp_ms) {
  p->pipeline->step(*scan, stamp_ms, p->filtered.data(), p->filtered.size(), &p->result);
  return p->result.yaw_rad;
}

int main(int argc, char** argv) {
  core::PipelineConfig config;
  if (argc < 2 || argc > 3 ||
      (argc == 3 && !core::parse_method(argv[2], &config.navigator.method))) {
    std::fprintf(stderr, "usage: %s LOG [axis|potential|nd]\n", argv[0]);
    return 2;
  }
  std::string error;
  auto reader = pasillo::logs::ScanLogReader::open(argv[1], pasillo::logs::LogOptions{}, &error);
  if (!reader) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  std::vector<pasillo::logs::LoggedScan> scans;
  pasillo::logs::LoggedScan scan;
  while (reader->next(&scan, &error)) scans.push_back(scan);
  if (!error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  Pipeline pipeline;
  pipeline.pipeline = std::make_unique<core::ScanPipeline>(config, *pipeline.workspace);
  double sum = 0.0;
  for (const auto& s : scans) {
    const core::ScanView view = s.view();
    sum +=
        static_cast<double>(pasillo_process_scan(&pipeline, &view, core::seconds_to_ms(s.stamp_s)));
  }
  std::printf("scans %zu checksum %.6f\n", scans.size(), sum);
  return 0;
}
