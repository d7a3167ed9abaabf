// The viewer's main loop (see viewer_app.hpp).
#include "components/viewer/viewer_app.hpp"

#include <opencv2/highgui.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <memory>

#include "components/common/dds/component_main.hpp"
#include "components/common/dds/shutdown_signal.hpp"
#include "components/viewer/frame_pipeline.hpp"
#include "components/viewer/frame_sinks.hpp"
#include "components/viewer/keys.hpp"
#include "components/viewer/labels.hpp"
#include "components/viewer/param_session.hpp"
#include "components/viewer/viewer_node.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr const char* kName = "pasillo-viewer";
constexpr const char* kWindow = "pasillo-viewer";
using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kCoalesce{15};  // wait for the rest of a scan's samples

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

SampleTime steady_time(Clock::time_point t) {
  return std::chrono::duration_cast<SampleTime>(t.time_since_epoch());
}

// The shown navigator is tuned; its events and replies are taken (never waits).
void poll_tuning(ViewerNode& node, ParamSession* tuning, const ViewModel& model,
                 Clock::time_point now) {
  tuning->follow(model.telemetry ? model.telemetry->source() : std::string(), now);
  for (const pasillo::msg::ParamEvent& e : node.take_param_events()) tuning->take_event(e, now);
  tuning->poll(now);
}

// The panel's copy, and the safety radius drawn as the node runs it.
void show_tuning(const TuningView& view, ViewModel* model) {
  model->tuning = view;
  for (const TunedParam& p : view.params) {
    if (p.key == "safety_radius_m") model->safety_radius_m = std::strtof(p.value.c_str(), nullptr);
  }
}

}  // namespace

int run_viewer(const ViewerSettings& settings, const dds::NodeOptions& options,
               const std::shared_ptr<spdlog::logger>& log) {
  try {
    dds::ShutdownSignal shutdown;
    FrameSinks sinks(settings, log);
    ViewerNode node(options, log);
    const char* display = std::getenv("DISPLAY");
    const bool window = settings.window && display != nullptr && display[0] != '\0';
    FramePipeline pipeline(settings, log);
    std::string error;
    if (!sinks.open(pipeline.size(), &error)) return dds::usage_error(kName, error, false);
    if (window) cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
    log->info("viewing window={} snapshot={} video={}", window,
              settings.snapshot_path.empty() ? "-" : settings.snapshot_path,
              settings.video_path.empty() ? "-" : settings.video_path);

    ViewModel model;
    model.safety_radius_m = settings.navigator.safety_radius_m;
    model.vehicle_radius_m = 0.5f * settings.navigator.nd.vehicle_diameter_m;
    const auto min_period = std::chrono::duration<double>(1.0 / std::max(settings.max_fps, 0.1));
    const auto max_period = std::chrono::duration<double>(1.0 / std::max(settings.min_fps, 0.1));
    const Clock::time_point start = Clock::now();
    Clock::time_point last_render = start - std::chrono::hours(1);
    bool quit = false;
    std::unique_ptr<ParamSession> tuning;
    if (node.param_client() != nullptr) {
      tuning = std::make_unique<ParamSession>(*node.param_client(), log);
    }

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
        case ActionKind::kParamSelect:
          if (tuning) tuning->select(action.code == 1 ? 1 : -1);
          break;
        case ActionKind::kParamStep:
          if (tuning) tuning->step(action.code == 1 ? 1 : -1, Clock::now());
          break;
        case ActionKind::kSnapshot:
          sinks.snapshot(pipeline.frame(), pipeline.frames(), "key");
          break;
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
      if (tuning) poll_tuning(node, tuning.get(), model, now);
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
      if (tuning) show_tuning(tuning->view(), &model);
      const cv::Mat& frame = pipeline.draw(&model, steady_time(last_render));
      if (window) {
        cv::imshow(kWindow, frame);
        handle_key(cv::waitKey(1));
      }
      sinks.add(frame, pipeline.frames());
      if (settings.max_frames > 0 && pipeline.frames() >= settings.max_frames) break;
    }

    if (pipeline.frame().empty()) {
      node.update(&model);
      pipeline.draw(&model, steady_time(Clock::now()));
    }
    sinks.snapshot(pipeline.frame(), pipeline.frames(), "exit");
    sinks.close();
    if (window) cv::destroyAllWindows();
    const ViewerCounters c = node.counters();
    const RenderTimes& times = pipeline.times();
    log->info(
        "summary frames={} scans_received={} scans_rendered={} telemetry_received={} "
        "render_ms_mean={:.2f} render_ms_p95={:.2f} render_ms_max={:.2f} duration_s={:.2f} "
        "video_frames={} signal={}",
        pipeline.frames(), c.scans, pipeline.scans_rendered(), c.telemetry, times.mean(),
        times.percentile(0.95), times.max(), seconds(Clock::now() - start), sinks.video_frames(),
        shutdown.signal_number());
    return sinks.exit_status();
  } catch (const dds::DdsError& e) {
    return dds::usage_error(kName, e.what(), false);
  } catch (const std::exception& e) {
    log->error("failed error=\"{}\"", e.what());
    return 1;
  }
}

}  // namespace viewer
}  // namespace pasillo
