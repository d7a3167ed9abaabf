// The viewer's main loop (see viewer_app.hpp).
#include "components/viewer/viewer_app.hpp"

#include <signal.h>
#include <opencv2/highgui.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <vector>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "components/viewer/field_estimate.hpp"
#include "components/viewer/frame_output.hpp"
#include "components/viewer/keys.hpp"
#include "components/viewer/labels.hpp"
#include "components/viewer/viewer_node.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr const char* kName = "pasillo-viewer";
constexpr const char* kWindow = "pasillo-viewer";
using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kCoalesce{15};     // wait for the rest of a scan's samples
constexpr std::chrono::seconds kNavigatorGridHold{2};  // a navigator grid is shown this long

std::atomic<bool> g_snapshot_requested{false};

extern "C" void on_snapshot_signal(int) {
  g_snapshot_requested.store(true);
}

// SIGUSR1 -> snapshot, for the lifetime of the loop.
class SnapshotSignal {
 public:
  SnapshotSignal() {
    struct sigaction action {};
    action.sa_handler = on_snapshot_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGUSR1, &action, &previous_);
  }
  ~SnapshotSignal() { sigaction(SIGUSR1, &previous_, nullptr); }

 private:
  struct sigaction previous_ {};
};

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Render times [ms] for the summary, in fixed memory (a viewer runs for hours): a
// histogram of 0.1 ms bins up to 1 s (percentiles to the bin's upper edge), with the
// exact mean and maximum.
class RenderTimes {
 public:
  RenderTimes() : bins_(kBins, 0u) {}
  void add(double ms) {
    const double v = std::max(0.0, ms);
    const size_t bin = std::min(kBins - 1, static_cast<size_t>(v / kBinMs));
    ++bins_[bin];
    ++count_;
    sum_ += v;
    max_ = std::max(max_, v);
  }
  double mean() const { return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_); }
  double max() const { return max_; }
  double percentile(double p) const {
    if (count_ == 0) return 0.0;
    const uint64_t rank = static_cast<uint64_t>(p * static_cast<double>(count_ - 1)) + 1;
    uint64_t seen = 0;
    for (size_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen >= rank) return std::min(max_, static_cast<double>(i + 1) * kBinMs);
    }
    return max_;
  }

 private:
  static constexpr size_t kBins = 10000;
  static constexpr double kBinMs = 0.1;
  std::vector<uint32_t> bins_;
  uint64_t count_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
};

}  // namespace

int run_viewer(const ViewerSettings& settings, const dds::NodeOptions& options,
               const std::shared_ptr<spdlog::logger>& log) {
  try {
    dds::ShutdownSignal shutdown;
    SnapshotSignal snapshot_signal;
    g_snapshot_requested.store(false);
    ViewerNode node(options, log);
    const char* display = std::getenv("DISPLAY");
    const bool window = settings.window && display != nullptr && display[0] != '\0';
    RenderOptions render = settings.render;
    render.world_panel = settings.world == WorldPanel::kOn;
    VideoOutput video(settings.video_path, settings.video_fps);
    std::string error;
    if (!video.open(frame_size(render), &error)) return dds::usage_error(kName, error, false);
    if (window) cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
    log->info("viewing window={} snapshot={} video={}", window,
              settings.snapshot_path.empty() ? "-" : settings.snapshot_path,
              settings.video_path.empty() ? "-" : settings.video_path);

    FieldEstimator estimator(settings.navigator.potential);
    ViewModel model;
    model.safety_radius_m = settings.navigator.safety_radius_m;
    model.vehicle_radius_m = 0.5f * settings.navigator.nd.vehicle_diameter_m;
    const auto min_period = std::chrono::duration<double>(1.0 / std::max(settings.max_fps, 0.1));
    const auto max_period = std::chrono::duration<double>(1.0 / std::max(settings.min_fps, 0.1));
    const Clock::time_point start = Clock::now();
    Clock::time_point last_render = start - std::chrono::hours(1);
    Clock::time_point rate_start = start;
    uint64_t rate_scans = 0;
    uint64_t rate_frames = 0;
    uint64_t frames = 0;
    uint64_t scans_rendered = 0;
    uint64_t last_scan_drawn = 0;
    uint64_t field_scan = 0;
    Clock::time_point last_navigator_grid = start - std::chrono::hours(1);
    GridOrigin shown_origin = GridOrigin::kNone;
    int exit_status = 0;
    bool quit = false;
    RenderTimes times;
    cv::Mat frame;

    auto snapshot = [&](const char* why) {
      if (settings.snapshot_path.empty() || frame.empty()) return;
      std::string reason;
      if (write_snapshot(settings.snapshot_path, frame, &reason)) {
        log->info("snapshot path={} frame={} why={}", settings.snapshot_path, frames, why);
      } else {
        log->error("snapshot_failed {}", reason);
        exit_status = 1;
      }
    };
    auto handle_key = [&](int key) {
      const KeyAction action = action_for_key(key);
      switch (action.kind) {
        case ActionKind::kNone: break;
        case ActionKind::kMethod:
          node.send_method(action.code);
          model.notice = "method " + method_label(action.code) + " (all)";
          break;
        case ActionKind::kNextNavigator: {
          const std::string current = model.yaw ? model.yaw->source() : std::string();
          const std::string next = next_navigator(model.navigators, current);
          if (next.empty()) {
            model.notice = "no navigator seen yet";
          } else {
            node.send_navigator(next);
            model.notice = "navigator " + next + " active";
          }
          break;
        }
        case ActionKind::kLaser: {
          namespace l = pasillo::msg::LaserCommand_Constants;
          node.send_laser(action.code);
          model.notice = action.code == l::INIT    ? "laser INIT"
                         : action.code == l::START ? "laser START"
                                                   : "laser STOP";
          break;
        }
        case ActionKind::kSnapshot: snapshot("key"); break;
        case ActionKind::kQuit: quit = true; break;
      }
    };

    while (!shutdown.requested() && !quit) {
      Clock::time_point now = Clock::now();
      if (settings.duration_s > 0.0 && seconds(now - start) >= settings.duration_s) break;
      const auto forced_in =
          std::chrono::duration_cast<std::chrono::milliseconds>(max_period - (now - last_render));
      const bool fresh = node.wait_for_data(
          std::clamp(forced_in, std::chrono::milliseconds(0), std::chrono::milliseconds(50)));
      if (window) handle_key(cv::waitKey(1));
      now = Clock::now();
      if (!fresh && now - last_render < max_period) continue;
      if (now - last_render < min_period) {
        shutdown.wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(
                              min_period - (now - last_render)) +
                          std::chrono::milliseconds(1));
        continue;
      }
      // A scan's telemetry follows it within a few milliseconds: draw them together.
      if (fresh) shutdown.wait_for(kCoalesce);
      last_render = Clock::now();
      node.update(&model);
      if (settings.world == WorldPanel::kAuto && (model.sim || model.world)) {
        render.world_panel = true;
      }
      // The navigator's grid when it sends one (kept between its --grid-every samples),
      // else the core's field of the latest scan.
      if (model.telemetry && model.telemetry->grid().rows() > 0 &&
          grid_from_telemetry(model.telemetry->grid(), &model.field)) {
        last_navigator_grid = last_render;
      } else if (model.scan && (model.field.origin != GridOrigin::kNavigator ||
                                last_render - last_navigator_grid > kNavigatorGridHold)) {
        if (model.stats.scans_received != field_scan || model.field.origin != GridOrigin::kViewer) {
          const float goal = model.telemetry && model.telemetry->axis_valid()
                                 ? model.telemetry->axis_angle_rad()
                                 : 0.0f;
          estimator.estimate(*model.scan, goal, &model.field);
          field_scan = model.stats.scans_received;
        }
      }
      if (model.field.origin != shown_origin) {
        shown_origin = model.field.origin;
        log->info("grid origin={}", shown_origin == GridOrigin::kNavigator ? "navigator"
                                    : shown_origin == GridOrigin::kViewer  ? "viewer"
                                                                           : "none");
      }
      if (seconds(now - rate_start) >= 1.0) {
        const double span = seconds(now - rate_start);
        model.stats.scan_rate_hz =
            static_cast<double>(model.stats.scans_received - rate_scans) / span;
        model.stats.render_fps = static_cast<double>(frames - rate_frames) / span;
        rate_start = now;
        rate_scans = model.stats.scans_received;
        rate_frames = frames;
      }
      const Clock::time_point t0 = Clock::now();
      frame = render_view(model, render);
      const double render_ms = 1e3 * seconds(Clock::now() - t0);
      times.add(render_ms);
      model.stats.render_ms = render_ms;
      model.stats.frames_rendered = ++frames;
      if (model.stats.scans_received != last_scan_drawn) {
        ++scans_rendered;
        last_scan_drawn = model.stats.scans_received;
      }
      if (window) {
        cv::imshow(kWindow, frame);
        handle_key(cv::waitKey(1));
      }
      video.write(frame);
      if (settings.snapshot_after > 0 && frames == settings.snapshot_after) snapshot("after");
      if (g_snapshot_requested.exchange(false)) snapshot("signal");
      if (settings.max_frames > 0 && frames >= settings.max_frames) break;
    }

    if (frame.empty()) {
      node.update(&model);
      frame = render_view(model, render);
    }
    snapshot("exit");
    video.close();
    if (window) cv::destroyAllWindows();
    const ViewerCounters c = node.counters();
    log->info(
        "summary frames={} scans_received={} scans_rendered={} telemetry_received={} "
        "render_ms_mean={:.2f} render_ms_p95={:.2f} render_ms_max={:.2f} duration_s={:.2f} "
        "video_frames={} signal={}",
        frames, c.scans, scans_rendered, c.telemetry, times.mean(), times.percentile(0.95),
        times.max(), seconds(Clock::now() - start), video.frames(), shutdown.signal_number());
    return exit_status;
  } catch (const dds::DdsError& e) {
    return dds::usage_error(kName, e.what(), false);
  } catch (const std::exception& e) {
    log->error("failed error=\"{}\"", e.what());
    return 1;
  }
}

}  // namespace viewer
}  // namespace pasillo
