// Bad input as a user meets it (docs/RELIABILITY.md, "Bad input"): every program and
// `pasillo` subcommand run for real with a bad option value, a bad configuration,
// scenario, launch or log file, or a device that is not one; each must exit with its
// status (2 for bad input) and one line on stderr naming what was wrong. The rows that
// other tests already hold are cited in the table, not repeated here.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "tests/kit/child_process.hpp"

namespace pasillo {
namespace {

// Scratch files every case may name, made once per test binary.
struct Files {
  std::string dir;
  std::string path(const std::string& name) const { return dir + "/" + name; }
};

const Files& files() {
  static const Files f = [] {
    Files out;
    char tmpl[] = "/tmp/pasillo_bad_input_XXXXXX";
    out.dir = ::mkdtemp(tmpl);
    const std::string shared = PASILLO_SHARED_DIR;
    auto write = [&](const std::string& name, const std::string& text) {
      std::ofstream(out.path(name), std::ios::binary) << text;
    };
    auto head = [&](const std::string& from, std::size_t bytes) {
      std::ifstream in(shared + from, std::ios::binary);
      std::string text(bytes, '\0');
      in.read(&text[0], static_cast<std::streamsize>(bytes));
      text.resize(static_cast<std::size_t>(in.gcount()));
      return text;
    };
    std::mt19937 rng(7);
    std::string garbage(5000, '\0');
    for (char& c : garbage) c = static_cast<char>(rng() & 0xFF);
    write("garbage.bin", garbage);
    write("truncated.dat", head("/data/real/urg04lx-breezyslam/exp1.dat", 3000));
    write("truncated.log.gz", head("/data/real/carmen/intel-corrected.log.gz", 100000));
    write("bad_key.yaml", "median:\n  half_windw: 2\n");
    write("bad_syntax.yaml", "median: [\n");
    write("navigator_bad_value.yaml", "safety_radius_m: -1\n");
    write("gateway_bad_value.yaml", "timing:\n  deadline_ms: lots\n");
    write("scenario_bad_syntax.yaml", "family: x\nwalls: [[\n");
    return out;
  }();
  return f;
}

// Removes the scratch files after the last case.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(files().dir); }
};
const ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

struct BadRun {
  std::string label;              // the row of docs/RELIABILITY.md
  std::vector<std::string> argv;  // "@name" is the scratch file `name`
  int status;                     // expected exit status
  std::string expect;             // the one stderr line contains this
};

void PrintTo(const BadRun& r, std::ostream* os) {
  *os << r.label;
}

class BadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(BadInput, ExitsWithItsStatusAndOneLine) {
  const BadRun& c = GetParam();
  std::vector<std::string> argv;
  for (const std::string& a : c.argv) argv.push_back(a[0] == '@' ? files().path(a.substr(1)) : a);
  kit::ChildProcess p(argv);
  const auto status = p.wait_exit(30.0);
  ASSERT_TRUE(status.has_value()) << c.label << ": did not exit";
  ASSERT_TRUE(WIFEXITED(*status)) << c.label << ": killed by a signal";
  EXPECT_EQ(WEXITSTATUS(*status), c.status) << c.label;
  const std::string err = p.stderr_text();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << c.label << ":\n" << err;
  EXPECT_NE(err.find(c.expect), std::string::npos) << c.label << ":\n" << err;
}

const char* const kGallery = PASILLO_SOURCE_DIR "/sim/scenarios/gallery.yaml";
const char* const kDat = PASILLO_SHARED_DIR "/data/real/urg04lx-breezyslam/exp1.dat";

INSTANTIATE_TEST_SUITE_P(
    Programs, BadInput,
    ::testing::Values(
        // pasillo-laser (options; --port /dev/null: LaserProcess.PortThatIsNeverASerialPort...)
        BadRun{"laser_frame_id",
               {PASILLO_LASER, "--port", "/dev/null", "--frame-id", ""},
               2,
               "--frame-id: must not be empty"},
        BadRun{"laser_cluster",
               {PASILLO_LASER, "--port", "/dev/null", "--cluster", "100"},
               2,
               "--cluster: Value 100 not in range 0 to 99"},
        BadRun{"laser_steps",
               {PASILLO_LASER, "--port", "/dev/null", "--start-step", "500", "--end-step", "100"},
               2,
               "--end-step must not be below --start-step"},
        BadRun{"laser_domain",
               {PASILLO_LASER, "--port", "/dev/null", "--domain", "300"},
               2,
               "--domain: Value 300 not in range 0 to 232"},
        BadRun{"laser_config_syntax",
               {PASILLO_LASER, "--port", "/dev/null", "--config", "@bad_syntax.yaml"},
               2,
               "bad_syntax.yaml:2: not valid YAML"},
        // pasillo-filter
        BadRun{"filter_config_key",
               {PASILLO_FILTER, "--config", "@bad_key.yaml"},
               2,
               "bad_key.yaml:2: key 'median.half_windw': unknown key"},
        BadRun{"filter_config_syntax",
               {PASILLO_FILTER, "--config", "@bad_syntax.yaml"},
               2,
               "bad_syntax.yaml:2: not valid YAML"},
        // pasillo-navigator
        BadRun{"navigator_hold",
               {PASILLO_NAVIGATOR, "--hold-ms", "5000"},
               2,
               "--hold-ms: Value 5000 not in range"},
        BadRun{"navigator_resend",
               {PASILLO_NAVIGATOR, "--resend-ms", "5"},
               2,
               "--resend-ms: Value 5 not in range"},
        BadRun{"navigator_grid_every",
               {PASILLO_NAVIGATOR, "--grid-every", "-1"},
               2,
               "--grid-every = -1"},
        BadRun{"navigator_id", {PASILLO_NAVIGATOR, "--id", ""}, 2, "--id: must not be empty"},
        BadRun{"navigator_config_value",
               {PASILLO_NAVIGATOR, "--config", "@navigator_bad_value.yaml"},
               2,
               "navigator_bad_value.yaml:1: key 'safety_radius_m'"},
        // pasillo-gateway
        BadRun{"gateway_destination",
               {PASILLO_GATEWAY, "--port", "/dev/null", "--destination", "-1"},
               2,
               "--destination -1: not a 64-bit hex address"},
        BadRun{"gateway_config_value",
               {PASILLO_GATEWAY, "--port", "/dev/null", "--config", "@gateway_bad_value.yaml"},
               2,
               "gateway_bad_value.yaml:2: key 'timing.deadline_ms'"},
        // pasillo-firmware-host
        BadRun{"firmware_link_not_a_tty",
               {PASILLO_FIRMWARE_HOST, "--link", "/dev/null", "--pwm-log", "@pwm.csv"},
               2,
               "/dev/null: not a terminal"},
        BadRun{"firmware_config_syntax",
               {PASILLO_FIRMWARE_HOST, "--link", "/dev/null", "--pwm-log", "@pwm.csv", "--config",
                "@bad_syntax.yaml"},
               2,
               "bad_syntax.yaml:2: not valid YAML"},
        // pasillo-viewer
        BadRun{"viewer_max_fps",
               {PASILLO_VIEWER, "--headless", "--max-fps", "0"},
               2,
               "--max-fps 0: must be in [1, 240] Hz"},
        BadRun{"viewer_navigator_config_key",
               {PASILLO_VIEWER, "--headless", "--navigator-config", "@bad_key.yaml"},
               2,
               "bad_key.yaml:1: key 'median': unknown key"},
        // pasillo-sim
        BadRun{"sim_scenario_syntax",
               {PASILLO_SIM, "--scenario", "@scenario_bad_syntax.yaml"},
               2,
               "scenario_bad_syntax.yaml:3: not valid YAML"},
        BadRun{"sim_time_limit",
               {PASILLO_SIM, "--scenario", kGallery, "--time-limit-s", "-1"},
               2,
               "--time-limit-s: expected a number >= 0, got '-1'"},
        BadRun{"sim_seed",
               {PASILLO_SIM, "--scenario", kGallery, "--seed", "-1"},
               2,
               "--seed: expected an integer >= 0, got '-1'"},
        // pasillo-urg-emulator
        BadRun{"urg_log_garbage",
               {PASILLO_URG_EMULATOR, "--log", "@garbage.bin"},
               2,
               "garbage.bin:1: expected stamp_s,angle_min_rad,angle_increment_rad,r0,... (got 2 "
               "fields)"},
        BadRun{"urg_log_truncated",
               {PASILLO_URG_EMULATOR, "--log", "@truncated.dat"},
               2,
               "truncated.dat:2: expected at least 706 fields"},
        BadRun{"urg_device_missing",
               {PASILLO_URG_EMULATOR, "--log", kDat, "--device", "/dev/pasillo-no-such-device"},
               1,
               "/dev/pasillo-no-such-device: cannot open: No such file or directory"},
        BadRun{"urg_scan_period",
               {PASILLO_URG_EMULATOR, "--log", kDat, "--scan-period-ms", "0"},
               2,
               "--scan-period-ms: Value 0 not in range 1 to 10000"},
        BadRun{"urg_hangup_after",
               {PASILLO_URG_EMULATOR, "--log", kDat, "--hangup-after-s", "-3"},
               2,
               "--hangup-after-s: expected a number >= 0, got '-3'"},
        // pasillo-xbee-emulator
        BadRun{"xbee_api_mode",
               {PASILLO_XBEE_EMULATOR, "--api-mode", "3"},
               2,
               "--api-mode: Value 3 not in range 1 to 2"},
        BadRun{"xbee_baud",
               {PASILLO_XBEE_EMULATOR, "--baud", "12345"},
               2,
               "--baud 12345 is not a supported rate"},
        // pasillo
        BadRun{"nav_offline_truncated_gzip",
               {PASILLO_CLI, "nav", "offline", "@truncated.log.gz"},
               2,
               "truncated.log.gz:3734: FLASER: expected 180 ranges"},
        BadRun{"nav_offline_garbage",
               {PASILLO_CLI, "nav", "offline", "@garbage.bin"},
               2,
               "garbage.bin:1: expected stamp_s,angle_min_rad,angle_increment_rad,r0,... (got 2 "
               "fields)"},
        BadRun{"nav_offline_svg_scan",
               {PASILLO_CLI, "nav", "offline", "--svg", "@x.svg", "--svg-scan", "-1", kDat},
               2,
               "--svg-scan: expected an integer >= 0, got '-1'"},
        BadRun{"chaos_replay_unsigned",
               {PASILLO_CLI, "chaos", "--kinds", "link_replay"},
               2,
               "pasillo chaos: --kinds: link_replay needs --signed (an unsigned link cannot "
               "refuse a replay: docs/LINK.md)"},
        BadRun{"topic_echo_count",
               {PASILLO_CLI, "topic", "echo", "rt/scan", "--count", "-1"},
               2,
               "--count: expected an integer >= 0, got '-1'"},
        BadRun{"topic_pub_count",
               {PASILLO_CLI, "topic", "pub", "rt/laser_cmd", "{\"command\":2}", "--count", "-2"},
               2,
               "--count: expected an integer >= 0, got '-2'"},
        BadRun{"topic_pub_rate",
               {PASILLO_CLI, "topic", "pub", "rt/laser_cmd", "{\"command\":2}", "--rate-hz", "-1"},
               2,
               "--rate-hz: expected a number > 0, got '-1'"},
        BadRun{"laser_command_timeout",
               {PASILLO_CLI, "laser", "init", "--timeout-s", "-1"},
               2,
               "--timeout-s: expected a number > 0, got '-1'"},
        BadRun{"nav_select_strength",
               {PASILLO_CLI, "nav", "select", "nd", "--strength", "x"},
               2,
               "--strength: expected a number >= 0, got 'x'"},
        BadRun{"rta_garbage", {PASILLO_CLI, "rta", "@garbage.bin"}, 2, "header: missing column"},
        BadRun{"config_describe",
               {PASILLO_CLI, "config", "describe", "nosuch"},
               2,
               "nosuch not in {laser,filter,navigator,gateway,firmware,sim,viewer}"},
        BadRun{"launch_garbage",
               {PASILLO_CLI, "launch", "@garbage.bin"},
               2,
               "garbage.bin:1: not valid YAML"},
        BadRun{"sim_batch_seed",
               {PASILLO_CLI, "sim", "batch", "--family", "gallery", "--seed", "-1"},
               2,
               "--seed: expected an integer >= 0, got '-1'"}),
    [](const ::testing::TestParamInfo<BadRun>& row) { return row.param.label; });

}  // namespace
}  // namespace pasillo
