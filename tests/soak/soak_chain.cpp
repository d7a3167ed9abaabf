// Starting and stopping the soak's processes.
#include "tests/soak/soak_chain.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>

namespace pasillo {
namespace soak {
namespace {

bool exists(const std::string& path) {
  return ::access(path.c_str(), F_OK) == 0;
}

// The last line of text holding marker, from the marker on; "" when none.
std::string last_line_with(const std::string& text, const std::string& marker) {
  std::istringstream in(text);
  std::string line, found;
  while (std::getline(in, line)) {
    const std::size_t at = line.find(marker);
    if (at != std::string::npos) found = line.substr(at);
  }
  return found;
}

// The line each program logs its counters in at exit.
const char* stop_marker(const std::string& name) {
  if (name == "viewer") return "summary ";
  if (name == "firmware-host") return "stopped;";
  if (name == "urg-emulator") return "";  // its last line
  if (name == "recorder") return "summary file=";
  return "stopped ";
}

}  // namespace

int64_t counter_in(const std::string& text, const std::string& marker, const std::string& key) {
  const std::string line = last_line_with(text, marker);
  const std::size_t at = line.find(key);
  if (at == std::string::npos) return -1;
  try {
    return std::stoll(line.substr(at + key.size()));
  } catch (const std::exception&) {
    return -1;
  }
}

SoakChain::SoakChain(ChainOptions options) : o_(std::move(options)) {}

SoakChain::~SoakChain() {
  stop();
}

SoakChain::Child* SoakChain::find(const std::string& name) {
  for (Child& c : children_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

bool SoakChain::launch(const std::string& name, std::vector<std::string> argv,
                       std::vector<std::string> env, std::string* error) {
  const std::string logs = o_.run_dir + "/logs/" + name;
  ::mkdir((o_.run_dir + "/logs").c_str(), 0755);
  ::mkdir(logs.c_str(), 0755);
  children_.push_back(
      Child{name, std::make_unique<kit::ChildProcess>(std::move(argv), std::move(env), logs)});
  if (children_.back().process->pid() > 0) return true;
  *error = "cannot start " + name;
  return false;
}

bool SoakChain::start(std::string* error) {
  const std::string gw_link = o_.run_dir + "/link-gateway";
  const std::string fw_link = o_.run_dir + "/link-firmware";
  const std::string pwm_log = o_.run_dir + "/pwm.csv";
  const std::string urg_link = o_.run_dir + "/urg";
  const std::string& cfg = o_.config_dir;
  tap_ = std::make_unique<test::LineTap>(gw_link, fw_link);
  if (!tap_->ok()) {
    *error = "serial line: " + tap_->error();
    return false;
  }
  const std::vector<std::string> env = kit::component_env(o_.domain, o_.profiles_dir);
  auto up = [&](const std::string& name, const std::string& path) {
    if (kit::wait_until([&] { return exists(path); }, 20.0)) return true;
    *error =
        name + " did not make " + path + " within 20 s:\n" + find(name)->process->stderr_text();
    return false;
  };
  // The firmware first: the line drops what nobody reads, so it must be reading before the
  // gateway's first frame (it opens the link before it writes the PWM log's header).
  if (!launch("firmware-host",
              {PASILLO_FIRMWARE_HOST, "--link", fw_link, "--mode", "companion", "--pwm-log",
               pwm_log, "--config", cfg + "/firmware.yaml"},
              {}, error) ||
      !up("firmware-host", pwm_log)) {
    return false;
  }
  std::vector<std::string> viewer_env = env;
  viewer_env.push_back("DISPLAY=");  // headless even under a desktop session
  // The flight recorder first among the DDS processes: every topic, from its first sample;
  // a new file every 5 min, as the deployed unit rotates (a file's chunk indexes, kept for its
  // summary, grow with it: about 40 KiB a minute at this rate).
  if (!launch("recorder",
              {PASILLO_CLI, "record", "--all", "-o", o_.run_dir + "/soak.mcap", "--compression",
               "zstd", "--split-duration", "300"},
              env, error) ||
      !launch("gateway",
              {PASILLO_GATEWAY, "--port", gw_link, "--transport", "uart", "--config",
               cfg + "/gateway.yaml"},
              env, error) ||
      !launch("viewer",
              {PASILLO_VIEWER, "--headless", "--navigator-config", cfg + "/navigator.yaml"},
              viewer_env, error) ||
      !launch("filter", {PASILLO_FILTER, "--config", cfg + "/filter.yaml"}, env, error) ||
      !launch("navigator",
              {PASILLO_NAVIGATOR, "--method", "nd", "--id", o_.navigator_id, "--config",
               cfg + "/navigator.yaml"},
              env, error)) {
    return false;
  }
  if (o_.laser_domain >= 0) {
    const std::vector<std::string> laser_env = kit::component_env(o_.laser_domain, o_.profiles_dir);
    if (!launch("urg-emulator", {PASILLO_URG_EMULATOR, "--log", o_.urg_log, "--pty-link", urg_link},
                laser_env, error) ||
        !up("urg-emulator", urg_link) ||
        !launch("laser", {PASILLO_LASER, "--port", urg_link, "--config", cfg + "/laser.yaml"},
                laser_env, error)) {
      return false;
    }
  }
  return true;
}

std::vector<std::pair<std::string, pid_t>> SoakChain::processes() const {
  std::vector<std::pair<std::string, pid_t>> out;
  for (const Child& c : children_) out.emplace_back(c.name, c.process->pid());
  return out;
}

std::optional<std::string> SoakChain::ended() {
  for (Child& c : children_) {
    if (c.process->running()) continue;
    const std::optional<int> status = c.process->wait_exit(0.0);
    std::string how = "?";
    if (status && WIFEXITED(*status)) how = "exit status " + std::to_string(WEXITSTATUS(*status));
    if (status && WIFSIGNALED(*status)) how = "signal " + std::to_string(WTERMSIG(*status));
    return c.name + " ended (" + how + "):\n" + last_line_with(c.process->stderr_text(), "");
  }
  return std::nullopt;
}

ChainFigures SoakChain::stop() {
  ChainFigures f;
  // Producers before consumers: every command the navigator sent is in the gateway's count,
  // and every frame the gateway sent (its last neutral included) in the firmware's.
  for (const char* name : {"navigator", "filter", "viewer", "gateway", "firmware-host", "laser",
                           "urg-emulator", "recorder"}) {
    Child* c = find(name);
    if (c == nullptr || !c->process) continue;
    if (std::string(name) == "firmware-host") {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last frames arrive
    }
    const std::optional<int> code = c->process->terminate(5.0);
    f.exit_codes[name] = code.value_or(-1);
    f.stop_lines[name] = last_line_with(c->process->stderr_text(), stop_marker(name));
    if (std::string(name) == "recorder") f.recorder_log = c->process->stderr_text();
    c->process.reset();
  }
  children_.clear();
  tap_.reset();
  return f;
}

}  // namespace soak
}  // namespace pasillo
