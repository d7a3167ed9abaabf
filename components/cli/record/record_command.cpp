// `pasillo record`: options, the main loop (discovery, flush every --flush-s,
// split, disk floor, SIGINT/SIGTERM) and the per-topic summary on exit.
#include "components/cli/record/record_command.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

#include "components/cli/live/live_dds.hpp"
#include "components/cli/record/recorder.hpp"
#include "components/common/cli_checks.hpp"
#include "components/common/dds/logging.hpp"
#include "components/common/dds/ros_names.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "components/common/mcap/compression.hpp"

namespace pasillo {
namespace cli {

namespace {

// How often the main loop looks at discovery, the clock and the disk [ms].
constexpr int kTickMs = 50;

std::vector<std::string> dds_names(const std::vector<std::string>& topics) {
  std::vector<std::string> out;
  for (const std::string& t : topics) out.push_back(dds::dds_topic_name(t));
  return out;
}

// The summary: one line per topic on stdout and in the log.
void report(Recorder& recorder, const std::shared_ptr<spdlog::logger>& log) {
  std::printf("%-24s %-40s %9s %9s %6s %8s %7s %s\n", "topic", "type", "received", "written",
              "lost", "rejected", "errors", "schema");
  for (const TopicCounts& c : recorder.counts()) {
    std::printf("%-24s %-40s %9llu %9llu %6llu %8llu %7llu %s\n",
                dds::ros_topic_name(c.topic).c_str(), c.type.c_str(),
                static_cast<unsigned long long>(c.received),
                static_cast<unsigned long long>(c.written), static_cast<unsigned long long>(c.lost),
                static_cast<unsigned long long>(c.rejected),
                static_cast<unsigned long long>(c.write_errors), c.schema ? "yes" : "none");
    log->info(
        "summary topic={} type={} received={} written={} lost={} rejected={} write_errors={} "
        "incompatible_qos={} schema={}",
        c.topic, c.type, c.received, c.written, c.lost, c.rejected, c.write_errors,
        c.incompatible_qos, c.schema ? "yes" : "none");
  }
  for (const std::string& path : recorder.files()) {
    std::printf("file %s\n", path.c_str());
    log->info("summary file={}", path);
  }
  std::fflush(stdout);
}

}  // namespace

CLI::App* add_record_command(CLI::App& app, RecordOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "record", "record DDS topics into MCAP files (ROS 2 profile; docs/RECORDING.md)");
  cmd->add_option("-o,--output", o->output,
                  "FILE.mcap, or a folder (default: pasillo_YYYYMMDD-HHMMSS.mcap here); an "
                  "existing file is never overwritten");
  cmd->add_option("--topics", o->topics, "topics to record (rt/scan or /scan)");
  cmd->add_flag("--all", o->all, "every topic, also those that start later");
  cmd->add_option("--exclude", o->exclude, "topics left out (with --all)");
  cmd->add_option("--attach", o->attach,
                  "files stored in every recorded file as attachments (the configuration "
                  "flown: navigator.yaml...): PATH or NAME=PATH; `pasillo nav replay` uses "
                  "the navigator's");
  cmd->add_option("--compression", o->compression, "chunk compression (default zstd)")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  cmd->add_option("--split-size", o->split_size_mb, "start a new file past this size [MB]")
      ->check(cli_checks::positive());
  cmd->add_option("--split-duration", o->split_duration_s, "start a new file after this long [s]")
      ->check(cli_checks::positive());
  cmd->add_option("--min-free-mb", o->min_free_mb,
                  "stop cleanly when less is free on the files' disk [MB] (default 100, 0 = "
                  "never)")
      ->check(cli_checks::non_negative());
  cmd->add_option("--flush-s", o->flush_s,
                  "end the chunk and hand it to the kernel this often [s] (default 1)")
      ->check(cli_checks::positive());
  cmd->add_option("--duration-s", o->duration_s, "stop after this long [s] (default: at SIGINT)")
      ->check(cli_checks::non_negative());
  return cmd;
}

int run_record(const RecordOptions& options) {
  if (options.topics.empty() && !options.all) return fail("record: give --topics or --all", 2);
  if (!options.topics.empty() && options.all) {
    return fail("record: --topics and --all exclude each other", 2);
  }
  RecorderSettings settings;
  settings.topics = dds_names(options.topics);
  settings.all = options.all;
  settings.exclude = dds_names(options.exclude);
  if (!mcap::parse_compression(options.compression, settings.compression)) {
    return fail("record: unknown compression " + options.compression, 2);
  }
  std::string attach_error;
  if (!read_attached_files(options.attach, &settings.attachments, &attach_error)) {
    return fail("record: " + attach_error, 2);
  }
  settings.split_size_mb = options.split_size_mb;
  settings.split_duration_s = options.split_duration_s;
  const bool split = options.split_size_mb > 0.0 || options.split_duration_s > 0.0;
  route_fastdds_log_to_stderr();
  const std::shared_ptr<spdlog::logger> log = dds::make_logger("record");

  return run_guarded([&]() -> int {
    RecordingFiles files(options.output, split, std::time(nullptr));
    std::error_code made;  // the files' folder is made when missing (a first flight)
    std::filesystem::create_directories(files.folder(), made);
    if (made) return fail("record: cannot make " + files.folder() + ": " + made.message(), 1);
    auto below_floor = [&](double* free_mb) {
      *free_mb = free_megabytes(files.folder());
      return options.min_free_mb > 0.0 && *free_mb >= 0.0 && *free_mb < options.min_free_mb;
    };
    double free_mb = 0.0;
    if (below_floor(&free_mb)) {
      std::fprintf(stderr,
                   "pasillo record: not started: %.0f MB free in %s, below --min-free-mb %g\n",
                   free_mb, files.folder().c_str(), options.min_free_mb);
      return kExitDiskFloor;
    }
    dds::ShutdownSignal shutdown;
    Recorder recorder(settings, files);
    recorder.start(node_options(options.dds, "pasillo-record"));
    const auto started = std::chrono::steady_clock::now();
    auto last_flush = started;
    int status = 0;
    while (!shutdown.wait_for(std::chrono::milliseconds(kTickMs))) {
      const auto now = std::chrono::steady_clock::now();
      const bool flush = now - last_flush >= std::chrono::duration<double>(options.flush_s);
      if (flush) last_flush = now;
      if (!recorder.tick(flush)) {
        std::fprintf(stderr, "pasillo record: stopped: %s\n", recorder.error().c_str());
        status = 1;
        break;
      }
      if (flush && below_floor(&free_mb)) {
        std::fprintf(stderr,
                     "pasillo record: stopped: %.0f MB free in %s, below --min-free-mb %g\n",
                     free_mb, files.folder().c_str(), options.min_free_mb);
        log->warn("disk_floor free_mb={:.0f} min_free_mb={}", free_mb, options.min_free_mb);
        status = kExitDiskFloor;
        break;
      }
      if (options.duration_s > 0.0 &&
          now - started >= std::chrono::duration<double>(options.duration_s)) {
        break;
      }
    }
    if (shutdown.requested()) log->info("stopping signal={}", shutdown.signal_number());
    if (!recorder.stop()) {
      std::fprintf(stderr, "pasillo record: closing failed: %s\n", recorder.error().c_str());
      status = 1;
    }
    report(recorder, log);
    return status;
  });
}

}  // namespace cli
}  // namespace pasillo
