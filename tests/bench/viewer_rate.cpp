// viewer_rate: does pasillo-viewer keep up with 10 Hz scans while it draws?
// Figures printed, never asserted (docs/VIEWER.md):
//   render:  render_view() and the viewer's own field evaluation, in process, on the
//            synthetic obstacle corridor with the core ND telemetry: mean, p95, max [ms].
//   process: the real pasillo-viewer, headless (with --video when asked), over loopback
//            DDS; this tool publishes rt/scan_filtered + rt/nav_telemetry + rt/yaw_cmd at
//            --rate-hz for --seconds, stops it with SIGTERM and reads its summary line:
//            scans received vs scans rendered, frames, render time per frame.
#include <signal.h>
#include <sys/wait.h>
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/viewer/field_estimate.hpp"
#include "components/viewer/render.hpp"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/components/viewer/synthetic.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Figures {
  double mean = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

Figures figures(std::vector<double> ms) {
  Figures f;
  if (ms.empty()) return f;
  std::sort(ms.begin(), ms.end());
  for (double v : ms) f.mean += v;
  f.mean /= static_cast<double>(ms.size());
  f.p95 = ms[static_cast<size_t>(0.95 * static_cast<double>(ms.size() - 1))];
  f.max = ms.back();
  return f;
}

template <class F>
Figures time_ms(int n, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    f();
    ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return figures(ms);
}

// The value of key=... in the summary line of text, -1 when absent.
double summary_value(const std::string& text, const std::string& key) {
  const size_t line = text.rfind("summary ");
  if (line == std::string::npos) return -1.0;
  const size_t at = text.find(" " + key + "=", line);
  if (at == std::string::npos) return -1.0;
  return std::atof(text.c_str() + at + key.size() + 2);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render time and received vs rendered rate of pasillo-viewer", "viewer_rate"};
  double seconds = 10.0;
  double rate_hz = 10.0;
  bool video = false;
  int iterations = 200;
  app.add_option("--seconds", seconds, "publishing time of the process run [s]");
  app.add_option("--rate-hz", rate_hz, "scan rate published [Hz]");
  app.add_flag("--video", video, "the viewer also writes an MJPG video");
  app.add_option("--iterations", iterations, "in-process render repetitions");
  CLI11_PARSE(app, argc, argv);

  using namespace pasillo;
  viewer::ViewModel model;
  model.scan = test::laser_scan(test::obstacle_corridor());
  model.telemetry = test::navigate(*model.scan, core::Method::kNd);
  viewer::FieldEstimator estimator{core::PotentialFieldConfig{}};
  const Figures field = time_ms(iterations, [&] {
    estimator.estimate(*model.scan, model.telemetry->axis_angle_rad(), &model.field);
  });
  const viewer::RenderOptions options;
  const Figures render = time_ms(iterations, [&] { (void)viewer::render_view(model, options); });
  viewer::RenderOptions no_field = options;
  no_field.heat_map = no_field.contours = no_field.gradient = false;
  const Figures overlays = time_ms(iterations, [&] { (void)viewer::render_view(model, no_field); });
  std::printf(
      "render in process (%d runs, %dx%d frame): render_view mean %.2f p95 %.2f max %.2f ms;"
      " viewer field evaluation mean %.2f p95 %.2f max %.2f ms\n",
      iterations, viewer::frame_size(options).width, viewer::frame_size(options).height,
      render.mean, render.p95, render.max, field.mean, field.p95, field.max);
  std::printf(
      "render in process without heat map, contours and arrows: mean %.2f p95 %.2f max "
      "%.2f ms\n",
      overlays.mean, overlays.p95, overlays.max);

  kit::LoopbackDomain domain("viewer-rate");
  auto* scan_writer =
      domain.writer<sensor_msgs::msg::LaserScanPubSubType>("rt/scan_filtered", "sensor_data");
  auto* telemetry_writer =
      domain.writer<pasillo::msg::NavTelemetryPubSubType>("rt/nav_telemetry", "telemetry");
  auto* yaw_writer = domain.writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/viewer-rate-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::vector<std::string> args = {PASILLO_VIEWER, "--headless", "--snapshot", dir + "/last.png"};
  if (video) {
    args.push_back("--video");
    args.push_back(dir + "/video.avi");
  }
  kit::ChildProcess viewer_process(args, domain.env());
  if (!kit::LoopbackDomain::wait_matched(scan_writer, 1, 30.0) ||
      !kit::LoopbackDomain::wait_matched(telemetry_writer, 1, 30.0)) {
    std::fprintf(stderr, "viewer_rate: pasillo-viewer did not match\n%s",
                 viewer_process.stderr_text().c_str());
    return 1;
  }
  sensor_msgs::msg::LaserScan scan = *model.scan;
  pasillo::msg::NavTelemetry telemetry = *model.telemetry;
  pasillo::msg::YawCommand yaw;
  yaw.source(telemetry.source());
  yaw.yaw_rad(telemetry.yaw_rad());
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const auto start = Clock::now();
  auto next = start;
  uint32_t published = 0;
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    scan.header().stamp(pasillo::dds::now_time());
    telemetry.sequence_number(published);
    yaw.sequence_number(published);
    scan_writer->write(scan);
    telemetry_writer->write(telemetry);
    yaw_writer->write(yaw);
    ++published;
    next += std::chrono::duration_cast<Clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::optional<int> status = viewer_process.terminate(10.0);
  const std::string log = viewer_process.stderr_text();
  const double received = summary_value(log, "scans_received");
  const double rendered = summary_value(log, "scans_rendered");
  const double frames = summary_value(log, "frames");
  const double duration = summary_value(log, "duration_s");
  std::printf(
      "process (%s, %.0f Hz for %.0f s): published %u, received %.0f, rendered %.0f (%.1f %% of "
      "received), frames %.0f in %.1f s; render per frame mean %.2f p95 %.2f max %.2f ms\n",
      video ? "headless + video" : "headless", rate_hz, seconds, published, received, rendered,
      received > 0 ? 100.0 * rendered / received : 0.0, frames, duration,
      summary_value(log, "render_ms_mean"), summary_value(log, "render_ms_p95"),
      summary_value(log, "render_ms_max"));
  std::filesystem::remove_all(dir);
  if (!status || *status != 0 || rendered <= 0) {
    std::fprintf(stderr, "viewer_rate: the viewer did not render or exit cleanly\n%s", log.c_str());
    return 1;
  }
  return 0;
}
