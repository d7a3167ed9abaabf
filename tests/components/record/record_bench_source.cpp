// A scan source for measuring the recorder: rt/scan at --rate-hz with
// --readings ranges like a laser in a corridor (two walls at 1.2 m, 1 mm
// resolution, +-10 mm noise from a fixed seed), for --duration-s.
//   record_bench_source --rate-hz 40 --readings 1081 --duration-s 60 (ROS_DOMAIN_ID etc.)
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include "components/common/dds/node.hpp"
#include "components/common/dds/topics.hpp"

int main(int argc, char** argv) {
  double rate_hz = 40.0;
  int readings = 1081;
  double duration_s = 60.0;
  CLI::App app{"rt/scan source for recorder measurements"};
  app.add_option("--rate-hz", rate_hz);
  app.add_option("--readings", readings);
  app.add_option("--duration-s", duration_s);
  CLI11_PARSE(app, argc, argv);

  pasillo::dds::NodeOptions options;
  options.name = "record-bench-source";
  pasillo::dds::Node node(options);
  auto* writer = node.make_writer<pasillo::dds::ScanTopic>();
  while (writer->matched() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));

  std::mt19937 random(1);
  std::uniform_real_distribution<float> noise(-0.01f, 0.01f);
  sensor_msgs::msg::LaserScan scan;
  scan.header().frame_id("laser");
  const float fov = 4.712f;
  scan.angle_min(-fov / 2);
  scan.angle_max(fov / 2);
  scan.angle_increment(fov / static_cast<float>(readings - 1));
  scan.scan_time(static_cast<float>(1.0 / rate_hz));
  scan.range_min(0.02f);
  scan.range_max(30.0f);
  std::vector<float> ranges(static_cast<std::size_t>(readings));
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const auto start = std::chrono::steady_clock::now();
  const long total = std::lround(duration_s * rate_hz);
  for (long i = 0; i < total; ++i) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period * i));
    for (int j = 0; j < readings; ++j) {
      const float angle = scan.angle_min() + static_cast<float>(j) * scan.angle_increment();
      const float wall = 1.2f / std::max(0.05f, std::fabs(std::sin(angle)));
      ranges[static_cast<std::size_t>(j)] =
          std::round(std::min(wall, 30.0f) * 1000.0f + noise(random) * 1000.0f) / 1000.0f;
    }
    scan.ranges(ranges);
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    scan.header().stamp().sec(
        static_cast<int32_t>(std::chrono::duration_cast<std::chrono::seconds>(now).count()));
    scan.header().stamp().nanosec(static_cast<uint32_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(now).count() % 1000000000));
    writer->write(scan);
  }
  std::printf("record_bench_source: %ld scans of %d readings at %g Hz\n", total, readings, rate_hz);
  return 0;
}
