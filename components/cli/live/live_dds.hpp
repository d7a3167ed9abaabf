// What the live `pasillo` commands share: the Node options from the command line, Fast
// DDS log lines kept off stdout, one-line errors, and waits for matching and delivery
// that a SIGINT ends.
#ifndef PASILLO_COMPONENTS_CLI_LIVE_LIVE_DDS_HPP
#define PASILLO_COMPONENTS_CLI_LIVE_LIVE_DDS_HPP

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <functional>
#include <string>

#include "components/cli/commands.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/shutdown_signal.hpp"

namespace pasillo {
namespace cli {

/// Exit status of a live command that could not do its job (nothing matched, no
/// acknowledgment, echo timed out); a one-line message was printed.
constexpr int kExitNotDone = 1;

/// The Node options of a live command; participant name `name`.
dds::NodeOptions node_options(const DdsOptions& options, const std::string& name);
/// Sends Fast DDS's own log lines to stderr, so that stdout carries only results.
void route_fastdds_log_to_stderr();
/// Prints "pasillo: error: <message>" (newlines flattened) on stderr; returns status.
int fail(const std::string& message, int status);
/// A duration for messages: "5", "0.25" [s].
std::string seconds_text(double seconds);
/// Runs body, turning a dds::DdsError into a one-line error with status 2 and any other
/// exception into one with status 1.
int run_guarded(const std::function<int()>& body);
/// Waits until matched() > 0, at most timeout_s [s]; false on timeout or shutdown.
bool wait_matched(const std::function<int()>& matched, double timeout_s,
                  dds::ShutdownSignal& shutdown);
/// Waits at most timeout_s [s] for every matched reader to acknowledge every sample of a
/// reliable writer; true when they did (always true for a best-effort writer).
bool wait_acknowledged(eprosima::fastdds::dds::DataWriter* writer, double timeout_s);

}  // namespace cli
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_CLI_LIVE_LIVE_DDS_HPP
