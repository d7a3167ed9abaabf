// `pasillo laser init|start|stop` (a LaserCommand on rt/laser_cmd) and `pasillo nav select`
// (a NavigatorSelect on rt/nav_select): one sample, written once a reader of the component
// it is meant for matched (the topic table's readers, by participant name from discovery:
// a recorder's reader does not count) and kept until every matched reader acknowledged it.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "components/cli/commands.hpp"
#include "components/cli/live/intended_readers.hpp"
#include "components/cli/live/live_dds.hpp"
#include "components/common/dds/conversions.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "components/common/dds/topics.hpp"

namespace pasillo {
namespace cli {
namespace {

// After our writer matched the component's reader, the time left for the reader's
// side of that match [ms]: a volatile reader that matches the writer after the write
// never gets the sample (and acknowledges it all the same); as `pasillo play` waits.
constexpr int kReaderSideMatchMs = 300;

// A method code outside 0..2: the navigator keeps its method (components/navigator/selection.cpp).
constexpr uint8_t kKeepMethod = 255;

// The YawCommand_Constants::METHOD_* code of a method name, -1 when it is none.
int method_code(const std::string& name) {
  if (name == "axis") return 0;
  if (name == "potential") return 1;
  if (name == "nd") return 2;
  return -1;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// Writes msg once on Topic: waits for a matched reader of Topic::readers (participant
// names), writes, waits for the acknowledgments of every matched reader, keeps the writer linger_s
// [s] more (a transient-local sample reaches late readers meanwhile), then checks the
// acknowledgments again.
template <class Topic>
int send_once(const DdsOptions& dds_options, const char* node_name, const typename Topic::Type& msg,
              double timeout_s, double linger_s, const std::string& what) {
  const char* topic = Topic::name;
  return run_guarded([&] {
    dds::ShutdownSignal shutdown;
    route_fastdds_log_to_stderr();
    IntendedReaders intended(participant_names(Topic::readers));
    dds::NodeOptions options = node_options(dds_options, node_name);
    options.listener = &intended;
    dds::Node node(options);
    auto* writer = node.make_writer<Topic>();
    const bool matched = wait_matched([&] { return intended.matched(); }, timeout_s, shutdown);
    if (!matched) {
      return fail("no " + intended.wanted() + " reader matched " + std::string(topic) + " within " +
                      seconds_text(timeout_s) + " s (readers matched: " +
                      joined(intended.matched_participants()) + "): " + what + " not delivered",
                  kExitNotDone);
    }
    shutdown.wait_for(std::chrono::milliseconds(kReaderSideMatchMs));
    const int readers_at_write = writer->matched();
    if (!writer->write(msg)) {
      return fail("writing " + std::string(topic) + " failed", kExitNotDone);
    }
    bool acknowledged = wait_acknowledged(writer->get(), timeout_s);
    if (linger_s > 0.0 && !shutdown.requested()) {
      shutdown.wait_for(std::chrono::milliseconds(static_cast<int64_t>(linger_s * 1000.0)));
      acknowledged = wait_acknowledged(writer->get(), timeout_s) && acknowledged;
    }
    const int readers = std::max(readers_at_write, writer->matched());
    if (!acknowledged) {
      return fail(
          what + " on " + topic + " not acknowledged within " + seconds_text(timeout_s) + " s",
          kExitNotDone);
    }
    std::printf("sent %s on %s: acknowledged by %d reader%s (%s)\n", what.c_str(), topic, readers,
                readers == 1 ? "" : "s", joined(intended.matched_participants()).c_str());
    std::fflush(stdout);
    return 0;
  });
}

}  // namespace

int run_laser_command(const LaserCommandOptions& options) {
  namespace cmd = pasillo::msg::LaserCommand_Constants;
  uint8_t code = 0;
  if (options.command == "init") {
    code = cmd::INIT;
  } else if (options.command == "start") {
    code = cmd::START;
  } else if (options.command == "stop") {
    code = cmd::STOP;
  } else {
    return fail("laser command '" + options.command + "' is not init, start or stop",
                kExitBadInput);
  }
  pasillo::msg::LaserCommand msg;
  msg.stamp(dds::now_time());
  msg.command(code);
  std::string what = options.command;
  for (char& c : what) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return send_once<dds::LaserCmdTopic>(options.dds, "pasillo-laser-cmd", msg, options.timeout_s,
                                       0.0, what);
}

int run_nav_select(const NavSelectOptions& options) {
  if (options.name.empty()) return fail("nav select: the navigator id is empty", kExitBadInput);
  pasillo::msg::NavigatorSelect msg;
  std::string what;
  const int broadcast_method = method_code(options.name);
  if (broadcast_method >= 0) {
    if (!options.method.empty() || options.inactive || options.strength >= 0) {
      return fail("nav select " + options.name +
                      " changes every navigator's method; --method, --inactive and --strength "
                      "need a navigator id",
                  kExitBadInput);
    }
    msg.target("");
    msg.method(static_cast<uint8_t>(broadcast_method));
    msg.active(true);
    msg.strength(-1);
    what = "method " + options.name + " for every navigator";
  } else {
    uint8_t method = kKeepMethod;
    if (!options.method.empty()) {
      const int code = method_code(options.method);
      if (code < 0) {
        return fail("--method '" + options.method + "' is not axis, potential or nd",
                    kExitBadInput);
      }
      method = static_cast<uint8_t>(code);
    }
    msg.target(options.name);
    msg.method(method);
    msg.active(!options.inactive);
    msg.strength(options.strength < 0 ? -1 : options.strength);
    what = std::string(options.inactive ? "inactive " : "active ") + options.name +
           (options.method.empty() ? "" : " with method " + options.method);
  }
  return send_once<dds::NavSelectTopic>(options.dds, "pasillo-nav-select", msg, options.timeout_s,
                                        options.linger_s, "selection " + what);
}

}  // namespace cli
}  // namespace pasillo
