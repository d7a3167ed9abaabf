// The status panel: navigator, yaw owner, laser, firmware and link, the viewer's
// rates, the heat map's colour scale, the overlay legend and the keys.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "components/viewer/labels.hpp"
#include "components/viewer/render_parts.hpp"

namespace pasillo {
namespace viewer {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

// Lines of "label  value", dim when the topic has not been heard from.
class Lines {
 public:
  Lines(cv::Mat& img, int x, int y) : img_(img), x_(x), y_(y) {}
  /// A section title; age_s [s] >= kStaleAfterS marks the section stale (its rows dim).
  void heading(const std::string& text, double age_s = -1.0) {
    y_ += 6;
    stale_ = age_s >= kStaleAfterS;
    char buf[48] = "";
    if (stale_) std::snprintf(buf, sizeof(buf), "  STALE %.1f s", age_s);
    put_text(img_, text + buf, x_, y_,
             stale_ ? cv::Scalar(60, 120, 230) : cv::Scalar(120, 200, 255), 0.48);
    y_ += 18;
  }
  void row(const std::string& label, const std::string& value, bool live = true) {
    const cv::Scalar c = live && !stale_ ? colour::kText : cv::Scalar(130, 130, 130);
    put_text(img_, label, x_, y_, c);
    put_text(img_, value, x_ + 96, y_, c);
    y_ += 17;
  }
  /// A row whose value is drawn in `value_colour`.
  void coloured_row(const std::string& label, const std::string& value,
                    const cv::Scalar& value_colour) {
    put_text(img_, label, x_, y_, colour::kText);
    put_text(img_, value, x_ + 96, y_, value_colour);
    y_ += 17;
  }
  int y() const { return y_; }

 private:
  cv::Mat& img_;
  int x_;
  int y_;
  bool stale_ = false;
};

void draw_colour_scale(cv::Mat& img, const HeatRange& range, GridOrigin origin, int x, int y) {
  const int height = 160;
  const int width = 18;
  for (int i = 0; i < height; ++i) {
    const int index = 255 - (i * 255) / (height - 1);
    const cv::Vec3b c = heat_colour(index);
    cv::line(img, cv::Point(x, y + i), cv::Point(x + width - 1, y + i),
             cv::Scalar(c[0], c[1], c[2]), 1, cv::LINE_8);
  }
  cv::rectangle(img, cv::Rect(x - 1, y - 1, width + 2, height + 2), cv::Scalar(160, 160, 160), 1);
  const std::string title = origin == GridOrigin::kNavigator ? "U [-] navigator" : "U [-] viewer";
  put_text(img, range.valid ? title : "U [-] (no grid)", x, y - 8);
  if (range.valid) {
    put_text(img, format("%.3g", range.hi), x + width + 6, y + 10);
    put_text(img, format("%.3g", 0.5 * (range.lo + range.hi)), x + width + 6, y + height / 2 + 4);
    put_text(img, format("%.3g", range.lo), x + width + 6, y + height);
  }
}

void draw_overlay_legend(cv::Mat& img, int x, int y) {
  struct Item {
    cv::Scalar c;
    const char* text;
  };
  const Item items[] = {
      {colour::kScan, "scan points"},          {colour::kAxis, "principal axis"},
      {colour::kYaw, "yaw set-point"},         {colour::kGap, "ND gap (fits)"},
      {colour::kGapNarrow, "ND gap (narrow)"}, {colour::kChosen, "chosen point"},
      {colour::kSafety, "safety radius"},      {colour::kFootprint, "footprint"},
      {colour::kGradient, "-grad U"},          {colour::kObstacle, "obstacles (firmware)"}};
  for (const Item& item : items) {
    cv::line(img, cv::Point(x, y - 4), cv::Point(x + 18, y - 4), item.c, 3, cv::LINE_8);
    put_text(img, item.text, x + 24, y, colour::kText, 0.4);
    y += 15;
  }
}

cv::Scalar level_colour(diagnostics::Level level) {
  switch (level) {
    case diagnostics::Level::kOk: return cv::Scalar(90, 200, 90);
    case diagnostics::Level::kWarn: return cv::Scalar(40, 200, 240);
    case diagnostics::Level::kError: return cv::Scalar(60, 60, 240);
    case diagnostics::Level::kStale: return cv::Scalar(150, 150, 150);
  }
  return colour::kText;
}

// One row per node of rt/diagnostics: its worst level and, when not OK, the first
// status that is not, e.g. "WARN  scan rate: rate too low: 4.0 Hz".
void draw_health(Lines& lines, const std::vector<diagnostics::NodeSnapshot>& health) {
  constexpr std::size_t kMaxRows = 7;
  lines.heading("health (rt/diagnostics)");
  if (health.empty()) {
    lines.row("nodes", "none heard", false);
    return;
  }
  for (std::size_t i = 0; i < health.size() && i < kMaxRows; ++i) {
    const diagnostics::NodeSnapshot& n = health[i];
    std::string text = diagnostics::level_name(n.level);
    for (const diagnostics::StatusSnapshot& s : n.statuses) {
      if (s.level != diagnostics::Level::kOk) {
        const std::size_t colon = s.name.find(": ");
        text += "  " + (colon == std::string::npos ? s.name : s.name.substr(colon + 2)) + ": " +
                s.message;
        break;
      }
    }
    if (text.size() > 44) text = text.substr(0, 41) + "...";
    lines.coloured_row(n.node, text, level_colour(n.level));
  }
  if (health.size() > kMaxRows) {
    lines.row("", "+" + std::to_string(health.size() - kMaxRows) + " more");
  }
}

}  // namespace

void draw_status_panel(cv::Mat roi, const ViewModel& m, const HeatRange& range) {
  Lines lines(roi, 12, 22);
  put_text(roi, "pasillo-viewer", 12, 22, cv::Scalar(255, 255, 255), 0.6);
  lines.row("", "");
  lines.heading("navigator", m.ages.telemetry_s);
  if (m.telemetry) {
    const pasillo::msg::NavTelemetry& t = *m.telemetry;
    lines.row("source", t.source() + "  #" + std::to_string(t.sequence_number()));
    lines.row("method", method_label(t.method()));
    lines.row("situation", situation_label(t.situation()));
    lines.row("compute", std::to_string(t.compute_us()) + " us");
    lines.row("yaw", format("%+.1f deg (target %+.1f)", t.yaw_rad() * kRadToDeg,
                            t.target_yaw_rad() * kRadToDeg));
    lines.row("axis", t.axis_valid() ? format("%+.1f deg, conf %.2f",
                                              t.axis_angle_rad() * kRadToDeg, t.axis_confidence())
                                     : std::string("none"));
    lines.row("nearest",
              std::isfinite(t.nearest_m()) ? format("%.2f m", t.nearest_m()) : std::string("none"));
    lines.row("gaps",
              std::to_string(t.gaps().size()) + ", chosen " + std::to_string(t.chosen_gap()));
  } else {
    lines.row("telemetry", "none (rt/nav_telemetry)", false);
  }
  lines.heading("rt/yaw_cmd owner", m.ages.yaw_s);
  if (m.yaw) {
    lines.row("source", m.yaw->source() + format(" %+.1f deg", m.yaw->yaw_rad() * kRadToDeg));
  } else {
    lines.row("source", "none", false);
  }
  if (m.link) {
    lines.row("gateway", m.link->yaw_owner_source().empty()
                             ? std::string("-")
                             : m.link->yaw_owner_source() + " strength " +
                                   std::to_string(m.link->yaw_owner_strength()));
  }
  lines.heading("laser");
  if (m.laser) {
    lines.row("state", laser_state_label(m.laser->state()) + "  " + m.laser->device());
    lines.row("frames", "good " + std::to_string(m.laser->frames_good()) + "  bad " +
                            std::to_string(m.laser->frames_bad()) +
                            (m.laser->open_failures() > 0
                                 ? "  failed opens " + std::to_string(m.laser->open_failures())
                                 : std::string()));
    if (!m.laser->error().empty()) lines.row("error", m.laser->error());
  } else {
    lines.row("state", "none (rt/laser_state)", false);
  }
  lines.heading("firmware / link", std::max(m.ages.firmware_s, m.ages.link_s));
  if (m.firmware) {
    const pasillo::msg::FirmwareTelemetry& f = *m.firmware;
    lines.row("mode", firmware_mode_label(f.mode()) + "  pulse " + std::to_string(f.pulse_us()) +
                          " us" + (f.failsafe() ? "  FAILSAFE" : ""));
  } else {
    lines.row("mode", "none (rt/firmware_telemetry)", false);
  }
  if (m.link) {
    const pasillo::msg::LinkStatus& l = *m.link;
    lines.row("link", l.transport() + (l.connected() ? " connected" : " DISCONNECTED") +
                          (l.deadline_alarm() ? "  DEADLINE" : ""));
    lines.row("frames",
              "good " + std::to_string(l.frames_good()) + "  bad " +
                  std::to_string(l.frames_bad()) +
                  (std::isfinite(l.rtt_last_ms()) ? format("  rtt %.1f ms", l.rtt_last_ms())
                                                  : std::string()));
  } else {
    lines.row("link", "none (rt/link_status)", false);
  }
  if (!m.playback) draw_health(lines, m.health);
  lines.heading(m.playback ? "viewer (recording)" : "viewer");
  lines.row("scans", format("%.1f Hz in, %.0f received", m.stats.scan_rate_hz,
                            static_cast<double>(m.stats.scans_received)));
  if (m.playback) {
    // A recording's frames depend on the recording only: no wall-clock figures.
    const Playback& p = *m.playback;
    lines.row("bag", format("%.1f / %.1f s", p.position_s, p.duration_s) +
                         format("  x%.3g  ", p.rate) +
                         (p.ended    ? "ended"
                          : p.paused ? "PAUSED"
                                     : "playing"));
    lines.row("messages", format("%.0f / %.0f, frame %.0f", static_cast<double>(p.messages),
                                 static_cast<double>(p.total),
                                 static_cast<double>(m.stats.frames_rendered + 1)));
  } else {
    lines.row("frames", format("%.1f fps, %.1f ms/frame", m.stats.render_fps, m.stats.render_ms));
  }
  if (!m.notice.empty()) lines.row("sent", m.notice);

  const int scale_y = lines.y() + 30;
  draw_colour_scale(roi, range, m.field.origin, 14, scale_y);
  draw_overlay_legend(roi, 150, scale_y);
}

}  // namespace viewer
}  // namespace pasillo
