// The replay picture's layout and its SVG rendering (see yaw_plot.hpp).
#include "components/cli/offline/yaw_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pasillo {
namespace cli {
namespace {

constexpr unsigned kRecorded = 0x1f77b4, kReplayed = 0xff7f0e, kDivergence = 0xd62728,
                   kAxis = 0x000000, kGrid = 0xdddddd;

double nice_step(double span, int ticks) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10.0 * p;
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return s;
}

// One panel: box in pixels, value ranges, and the series mapped into it.
struct Panel {
  double left, top, width, height, t_max, y_min, y_max;
  double x(double t) const { return left + t / t_max * width; }
  double y(double v) const { return top + (y_max - v) / (y_max - y_min) * height; }
};

void frame(const Panel& p, const std::string& y_label, YawPlotLayout* out) {
  const double y_step = nice_step(p.y_max - p.y_min, 6);
  for (double v = std::ceil(p.y_min / y_step) * y_step; v <= p.y_max + 1e-9; v += y_step) {
    out->lines.push_back({{{p.x(0), p.y(v)}, {p.x(p.t_max), p.y(v)}}, kGrid, 1, false});
    out->texts.push_back({p.left - 55, p.y(v) + 4, number(v), 12});
  }
  const double t_step = nice_step(p.t_max, 10);
  for (double t = 0; t <= p.t_max + 1e-9; t += t_step) {
    out->lines.push_back({{{p.x(t), p.y(p.y_min)}, {p.x(t), p.y(p.y_max)}}, kGrid, 1, false});
    out->texts.push_back({p.x(t) - 8, p.top + p.height + 18, number(t), 12});
  }
  const double r = p.left + p.width, b = p.top + p.height;
  out->lines.push_back(
      {{{p.left, p.top}, {r, p.top}, {r, b}, {p.left, b}, {p.left, p.top}}, kAxis, 1, false});
  out->texts.push_back({p.left - 55, p.top - 8, y_label, 13});
}

// The series as polylines, broken where a value is missing.
void series(const Panel& p, const std::vector<double>& t, const std::vector<double>& v,
            unsigned rgb, double width, YawPlotLayout* out) {
  PlotLine line{{}, rgb, width, false};
  for (std::size_t i = 0; i < t.size() && i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      if (line.points.size() > 1) out->lines.push_back(line);
      line.points.clear();
      continue;
    }
    line.points.emplace_back(p.x(t[i]), p.y(std::clamp(v[i], p.y_min, p.y_max)));
  }
  if (line.points.size() > 1) out->lines.push_back(line);
}

std::string hex(unsigned rgb) {
  char s[8];
  std::snprintf(s, sizeof s, "#%06x", rgb & 0xffffffu);
  return s;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

}  // namespace

YawPlotLayout layout_yaw_plot(const YawPlot& plot) {
  YawPlotLayout out;
  double t_max = 1e-3, yaw = 1.0, err = 1e-6;
  std::vector<double> error(plot.t_s.size(), std::nan(""));
  for (std::size_t i = 0; i < plot.t_s.size(); ++i) {
    t_max = std::max(t_max, plot.t_s[i]);
    for (double v : {plot.recorded_deg[i], plot.replayed_deg[i]}) {
      if (std::isfinite(v)) yaw = std::max(yaw, std::fabs(v));
    }
    error[i] = plot.replayed_deg[i] - plot.recorded_deg[i];  // NaN unless both exist
    if (std::isfinite(error[i])) err = std::max(err, std::fabs(error[i]));
  }
  const double left = 80, width = out.width - left - 40;
  const Panel upper{left, 60, width, 380, t_max, -1.05 * yaw, 1.05 * yaw};
  const Panel lower{left, 500, width, 150, t_max, -1.05 * err, 1.05 * err};
  out.texts.push_back({left, 28, plot.title, 16});
  frame(upper, "yaw set-point [deg]", &out);
  frame(lower, "replayed - recorded [deg]", &out);
  out.texts.push_back({left + width / 2 - 30, lower.top + lower.height + 40, "time [s]", 13});
  if (plot.divergence_t_s) {
    for (const Panel* p : {&upper, &lower}) {
      const double x = p->x(*plot.divergence_t_s);
      out.lines.push_back({{{x, p->top}, {x, p->top + p->height}}, kDivergence, 1, true});
    }
    out.texts.push_back({upper.x(*plot.divergence_t_s) + 4, upper.top + 14,
                         "first divergence " + number(*plot.divergence_t_s) + " s", 12});
  }
  // Replayed wide underneath, recorded thin on top: where they agree, blue on orange.
  series(upper, plot.t_s, plot.replayed_deg, kReplayed, 3, &out);
  series(upper, plot.t_s, plot.recorded_deg, kRecorded, 1, &out);
  series(lower, plot.t_s, error, kDivergence, 1.5, &out);
  // The legend, top right.
  const double lx = left + width - 200;
  out.lines.push_back({{{lx, 42}, {lx + 30, 42}}, kRecorded, 2, false});
  out.texts.push_back({lx + 36, 46, "recorded", 12});
  out.lines.push_back({{{lx + 100, 42}, {lx + 130, 42}}, kReplayed, 3, false});
  out.texts.push_back({lx + 136, 46, "replayed", 12});
  return out;
}

std::string render_yaw_svg(const YawPlotLayout& layout) {
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    std::to_string(layout.width) + "\" height=\"" + std::to_string(layout.height) +
                    "\" font-family=\"sans-serif\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  char num[64];
  for (const PlotLine& line : layout.lines) {
    svg += "<polyline fill=\"none\" stroke=\"" + hex(line.rgb) + "\" stroke-width=\"" +
           number(line.width) + "\"" + (line.dashed ? " stroke-dasharray=\"5,3\"" : "") +
           " points=\"";
    for (const auto& [x, y] : line.points) {
      std::snprintf(num, sizeof num, "%.1f,%.1f ", x, y);
      svg += num;
    }
    svg += "\"/>\n";
  }
  for (const PlotText& t : layout.texts) {
    std::snprintf(num, sizeof num, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"%g\">", t.x, t.y,
                  t.size);
    svg += num + escape(t.text) + "</text>\n";
  }
  return svg + "</svg>\n";
}

}  // namespace cli
}  // namespace pasillo
