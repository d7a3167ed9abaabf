// Helpers of the live `pasillo` commands (see live_dds.hpp).
#include "components/cli/live/live_dds.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>

namespace pasillo {
namespace cli {

namespace fdds = eprosima::fastdds::dds;

dds::NodeOptions node_options(const DdsOptions& options, const std::string& name) {
  dds::NodeOptions node;
  node.name = name;
  node.profile = options.profile;
  node.identity = options.identity.empty() && std::getenv("PASILLO_IDENTITY") == nullptr
                      ? std::string("operator")
                      : options.identity;
  node.profiles_dir = options.profiles_dir;
  node.domain_id = options.domain_id;
  return node;
}

void route_fastdds_log_to_stderr() {
  fdds::Log::ClearConsumers();
  auto consumer = std::make_unique<fdds::StdoutErrConsumer>();
  consumer->stderr_threshold(fdds::Log::Kind::Info);
  fdds::Log::RegisterConsumer(std::move(consumer));
}

int fail(const std::string& message, int status) {
  std::string line = message;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::fprintf(stderr, "pasillo: error: %s\n", line.c_str());
  return status;
}

std::string seconds_text(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", seconds);
  return buf;
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const dds::DdsError& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitNotDone);
  }
}

bool wait_matched(const std::function<int()>& matched, double timeout_s,
                  dds::ShutdownSignal& shutdown) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (matched() <= 0) {
    if (std::chrono::steady_clock::now() >= end) return false;
    if (shutdown.wait_for(std::chrono::milliseconds(20))) return false;
  }
  return true;
}

bool wait_acknowledged(fdds::DataWriter* writer, double timeout_s) {
  if (writer->get_qos().reliability().kind != fdds::RELIABLE_RELIABILITY_QOS) return true;
  return writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
             static_cast<long double>(timeout_s))) == ReturnCode_t::RETCODE_OK;
}

}  // namespace cli
}  // namespace pasillo
