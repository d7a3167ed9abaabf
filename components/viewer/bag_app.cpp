// The viewer on a recording (see bag_app.hpp).
#include "components/viewer/bag_app.hpp"

#include <opencv2/highgui.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "components/viewer/bag_control.hpp"
#include "components/viewer/bag_player.hpp"
#include "components/viewer/frame_pipeline.hpp"
#include "components/viewer/frame_sinks.hpp"
#include "components/viewer/keys.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr const char* kName = "pasillo-viewer";
constexpr const char* kWindow = "pasillo-viewer (recording)";
using Clock = std::chrono::steady_clock;

int64_t to_ns(double seconds) {
  return std::llround(seconds * 1e9);
}

double to_s(int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

}  // namespace

int run_bag_viewer(const ViewerSettings& settings, const BagOptions& bag,
                   const std::shared_ptr<spdlog::logger>& log) {
  try {
    BagPlayer player;
    std::string error;
    if (!player.open(bag.path, &error)) return dds::usage_error(kName, error, false);
    const int64_t start_ns = to_ns(bag.start_s);
    if (start_ns > player.duration_ns()) {
      char text[160];
      std::snprintf(text, sizeof text, "--bag-start %g: after the end of %s (%.3f s)", bag.start_s,
                    bag.path.c_str(), to_s(player.duration_ns()));
      return dds::usage_error(kName, text, false);
    }
    dds::ShutdownSignal shutdown;
    FrameSinks sinks(settings, log);
    FramePipeline pipeline(settings, log);
    if (!sinks.open(pipeline.size(), &error)) return dds::usage_error(kName, error, false);
    const char* display = std::getenv("DISPLAY");
    const bool window = settings.window && display != nullptr && display[0] != '\0';
    PlaybackClock clock(player.duration_ns(), start_ns, bag.rate);
    log->info(
        "playing bag={} messages={} duration_s={:.3f} topics=\"{}\" unreadable_bytes={} "
        "start_s={:.3f} rate={} loop={} window={} snapshot={} video={}",
        bag.path, player.size(), to_s(player.duration_ns()), player.topic_summary(),
        player.unreadable_bytes(), to_s(clock.position_ns()), clock.rate(), bag.loop, window,
        settings.snapshot_path.empty() ? "-" : settings.snapshot_path,
        settings.video_path.empty() ? "-" : settings.video_path);
    if (window) cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);

    ViewModel model;
    model.safety_radius_m = settings.navigator.safety_radius_m;
    model.vehicle_radius_m = 0.5f * settings.navigator.nd.vehicle_diameter_m;
    LatestSamples samples;
    const int64_t played_limit = settings.duration_s > 0.0 ? to_ns(settings.duration_s) : -1;
    int64_t played = 0;  // recorded time played [ns] (--duration-s)
    bool quit = false;
    const Clock::time_point wall_start = Clock::now();

    // The frame at the clock's position: the same handlers, the same pipeline as live.
    auto draw = [&]() -> const cv::Mat& {
      const SampleTime now(clock.position_ns());
      samples.fill(&model, now);
      Playback p;
      p.position_s = to_s(clock.position_ns());
      p.duration_s = to_s(clock.duration_ns());
      p.rate = clock.rate();
      p.paused = clock.paused();
      p.ended = clock.at_end() && !bag.loop;
      p.messages = player.applied();
      p.total = player.size();
      model.playback = p;
      return pipeline.draw(&model, now);
    };
    auto limits_reached = [&] {
      return (settings.max_frames > 0 && pipeline.frames() >= settings.max_frames) ||
             (played_limit >= 0 && played >= played_limit);
    };
    auto move_to = [&](int64_t position_ns) {
      const int64_t before = clock.position_ns();
      clock.seek_to(position_ns);
      if (clock.position_ns() > before) played += clock.position_ns() - before;
    };

    if (!window) {
      // Frames at recorded times: one every rate / video_fps recorded seconds.
      const int64_t step = std::max<int64_t>(1, to_ns(clock.rate() / settings.video_fps));
      while (!shutdown.requested()) {
        player.play_to(clock.position_ns(), &samples);
        const cv::Mat& frame = draw();
        sinks.add(frame, pipeline.frames());
        if (limits_reached()) break;
        if (clock.at_end()) {
          if (!bag.loop) break;
          clock.seek_to(start_ns);
        } else {
          move_to(clock.position_ns() + step);
        }
      }
    } else {
      // Playback on the wall clock; a frame when messages were applied or a key acted,
      // at most max_fps, at least min_fps.
      const int wait_ms = std::max(1, static_cast<int>(1000.0 / std::max(settings.max_fps, 1.0)));
      const auto max_period = std::chrono::duration<double>(1.0 / std::max(settings.min_fps, 0.1));
      Clock::time_point last_wall = Clock::now();
      Clock::time_point last_render = last_wall - std::chrono::hours(1);
      bool dirty = true;
      while (!shutdown.requested() && !quit) {
        const int key = cv::waitKey(wait_ms);
        const BagKey playback_key = bag_key(key);
        if (playback_key == BagKey::kStep) {
          clock.apply(playback_key);
          if (const auto at = player.step(&samples)) move_to(*at);
          dirty = true;
        } else if (playback_key != BagKey::kNone) {
          if (playback_key == BagKey::kPause && clock.paused() && clock.at_end()) {
            clock.seek_to(start_ns);  // resuming at the end plays it again
          }
          clock.apply(playback_key);
          dirty = true;
        }
        if (playback_key != BagKey::kNone) {
          log->info("playback key={} position_s={:.3f} rate={} paused={} messages_applied={}",
                    static_cast<char>(key & 0xFF), to_s(clock.position_ns()), clock.rate(),
                    clock.paused(), player.applied());
        } else {
          const KeyAction action = action_for_key(key);
          if (action.kind == ActionKind::kSnapshot) {
            sinks.snapshot(pipeline.frame(), pipeline.frames(), "key");
          } else if (action.kind == ActionKind::kQuit) {
            quit = true;
          } else if (action.kind != ActionKind::kNone) {
            model.notice = "recording: nothing is sent";
            dirty = true;
          }
        }
        const Clock::time_point now = Clock::now();
        const int64_t before = clock.position_ns();
        clock.advance(
            std::chrono::duration_cast<std::chrono::nanoseconds>(now - last_wall).count());
        last_wall = now;
        played += clock.position_ns() - before;
        if (clock.at_end()) {
          if (bag.loop && !clock.paused()) {
            clock.seek_to(start_ns);
          } else if (!clock.paused()) {
            clock.set_paused(true);  // stays on the last frame until a key
            dirty = true;
          }
        }
        if (player.play_to(clock.position_ns(), &samples) > 0) dirty = true;
        if (!dirty && now - last_render < max_period) continue;
        last_render = now;
        dirty = false;
        const cv::Mat& frame = draw();
        cv::imshow(kWindow, frame);
        sinks.add(frame, pipeline.frames());
        if (limits_reached()) break;
      }
    }

    if (pipeline.frame().empty()) draw();
    sinks.snapshot(pipeline.frame(), pipeline.frames(), "exit");
    sinks.close();
    if (window) cv::destroyAllWindows();
    const RenderTimes& times = pipeline.times();
    log->info(
        "summary frames={} messages_applied={} messages={} undecodable={} scans_rendered={} "
        "position_s={:.3f} played_s={:.3f} render_ms_mean={:.2f} render_ms_p95={:.2f} "
        "render_ms_max={:.2f} duration_s={:.2f} video_frames={} signal={}",
        pipeline.frames(), player.applied(), player.size(), player.undecodable(),
        pipeline.scans_rendered(), to_s(clock.position_ns()), to_s(played), times.mean(),
        times.percentile(0.95), times.max(),
        std::chrono::duration<double>(Clock::now() - wall_start).count(), sinks.video_frames(),
        shutdown.signal_number());
    return sinks.exit_status();
  } catch (const std::exception& e) {
    log->error("failed error=\"{}\"", e.what());
    return 1;
  }
}

}  // namespace viewer
}  // namespace pasillo
