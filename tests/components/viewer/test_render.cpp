// pasillo_viewer_render without DDS: known scans and telemetry drawn to a
// frame (and to PNG files in the test's temporary folder), then the pixels
// checked: the principal axis red along its angle, the heat map spanning the
// colour scale with each cell's colour in place, the descent arrows and the
// yaw arrow pointing the right way, ND gaps and the chosen point where the
// telemetry puts them, scan points white, the world panel with the trajectory.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "components/viewer/field_estimate.hpp"
#include "components/viewer/render.hpp"
#include "tests/components/viewer/synthetic.hpp"

namespace pasillo {
namespace viewer {
namespace {

bool same(const cv::Vec3b& p, const cv::Scalar& c) {
  return p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
}

// True when some pixel of the (2r+1)^2 window around p has colour c.
bool colour_near(const cv::Mat& img, cv::Point2f p, const cv::Scalar& c, int r = 1) {
  const int x0 = static_cast<int>(std::lround(p.x));
  const int y0 = static_cast<int>(std::lround(p.y));
  for (int y = y0 - r; y <= y0 + r; ++y) {
    for (int x = x0 - r; x <= x0 + r; ++x) {
      if (x >= 0 && y >= 0 && x < img.cols && y < img.rows && same(img.at<cv::Vec3b>(y, x), c)) {
        return true;
      }
    }
  }
  return false;
}

// Index 0..255 of the viridis colour nearest to p, and its squared distance.
int nearest_heat_index(const cv::Vec3b& p, int* distance2 = nullptr) {
  int best = 0;
  int best_d = std::numeric_limits<int>::max();
  for (int i = 0; i < 256; ++i) {
    const cv::Vec3b c = heat_colour(i);
    int d = 0;
    for (int k = 0; k < 3; ++k) d += (p[k] - c[k]) * (p[k] - c[k]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  if (distance2 != nullptr) *distance2 = best_d;
  return best;
}

// Pixels of colour c in the robot view of img (the legend repeats every colour).
std::vector<cv::Point> pixels_of(const cv::Mat& img, const cv::Scalar& c) {
  const RenderOptions o;
  std::vector<cv::Point> out;
  for (int y = 0; y < std::min(img.rows, static_cast<int>(o.view_px)); ++y) {
    for (int x = 0; x < std::min(img.cols, static_cast<int>(o.view_px)); ++x) {
      if (same(img.at<cv::Vec3b>(y, x), c)) out.emplace_back(x, y);
    }
  }
  return out;
}

void save(const cv::Mat& frame, const std::string& name) {
  cv::imwrite(::testing::TempDir() + "viewer_" + name + ".png", frame);
}

RenderOptions only(bool RenderOptions::*layer) {
  RenderOptions o;
  o.heat_map = o.contours = o.rings = o.gradient = o.scan = o.safety_radius = o.axis = o.gaps =
      o.yaw_arrow = o.footprint = o.obstacles = false;
  o.*layer = true;
  return o;
}

// A model of the obstacle corridor with the core's ND telemetry and the viewer's field.
ViewModel corridor_model() {
  ViewModel m;
  m.scan = test::laser_scan(test::obstacle_corridor());
  m.telemetry = test::navigate(*m.scan, core::Method::kNd);
  FieldEstimator estimator{core::PotentialFieldConfig{}};
  EXPECT_TRUE(estimator.estimate(*m.scan, m.telemetry->axis_angle_rad(), &m.field));
  return m;
}

TEST(ViewTransform, RobotFrameIsXUpYLeft) {
  const RenderOptions o;
  const ViewTransform t(o);
  const cv::Point2f c = t.to_pixel(0.0f, 0.0f);
  EXPECT_FLOAT_EQ(c.x, 0.5f * static_cast<float>(o.view_px));
  EXPECT_FLOAT_EQ(c.y, 0.5f * static_cast<float>(o.view_px));
  EXPECT_LT(t.to_pixel(1.0f, 0.0f).y, c.y);  // forward is up
  EXPECT_LT(t.to_pixel(0.0f, 1.0f).x, c.x);  // left is left
  const cv::Point2f back = t.to_metres(t.to_pixel(1.5f, -2.0f).x, t.to_pixel(1.5f, -2.0f).y);
  EXPECT_NEAR(back.x, 1.5f, 1e-5f);
  EXPECT_NEAR(back.y, -2.0f, 1e-5f);
}

TEST(Render, PrincipalAxisIsRedAlongItsAngle) {
  ViewModel m = corridor_model();
  m.telemetry->gaps().clear();
  m.telemetry->chosen_gap(-1);
  m.telemetry->axis_valid(true);
  const float angle = 0.3f;
  m.telemetry->axis_angle_rad(angle);
  m.telemetry->yaw_rad(-0.9f);
  const RenderOptions o;
  const cv::Mat frame = render_view(m, o);
  save(frame, "axis");
  const ViewTransform t(o);
  int red = 0;
  int samples = 0;
  for (float r = 1.3f; r <= 3.5f; r += 0.1f) {
    for (float sign : {1.0f, -1.0f}) {
      ++samples;
      if (colour_near(frame, t.to_pixel(sign * r * std::cos(angle), sign * r * std::sin(angle)),
                      colour::kAxis)) {
        ++red;
      }
      // Half a metre off the axis, across it: not red.
      const cv::Point2f off = t.to_pixel(sign * r * std::cos(angle) - 0.5f * std::sin(angle),
                                         sign * r * std::sin(angle) + 0.5f * std::cos(angle));
      EXPECT_FALSE(colour_near(frame, off, colour::kAxis, 2)) << "r=" << r;
    }
  }
  EXPECT_GE(red, samples - 2) << red << " of " << samples << " axis samples red";
  // No axis drawn when the navigator found none.
  m.telemetry->axis_valid(false);
  EXPECT_TRUE(pixels_of(render_view(m, o), colour::kAxis).empty());
}

TEST(Render, HeatMapSpansTheScaleWithEveryCellInPlace) {
  const ViewModel m = corridor_model();
  ASSERT_FALSE(m.field.empty());
  RenderOptions o = only(&RenderOptions::heat_map);
  const cv::Mat frame = render_view(m, o);
  save(frame, "heat_map");
  const ViewTransform t(o);
  float lo = std::numeric_limits<float>::infinity();
  float hi = -lo;
  for (float v : m.field.values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  ASSERT_GT(hi, lo);
  // Cell centres: the colour of the cell's own value (bilinear sampling: within a few steps).
  std::set<int> indices;
  int checked = 0;
  for (int r = 1; r < m.field.rows - 1; r += 3) {
    for (int c = 1; c < m.field.cols - 1; c += 3) {
      const float x = m.field.x_min_m + (static_cast<float>(c) + 0.5f) * m.field.cell_m;
      const float y = m.field.y_min_m + (static_cast<float>(r) + 0.5f) * m.field.cell_m;
      const cv::Point2f p = t.to_pixel(x, y);
      const cv::Vec3b px = frame.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
      int d2 = 0;
      const int got = nearest_heat_index(px, &d2);
      EXPECT_LE(d2, 12) << "not a viridis colour at cell " << r << "," << c;
      const int want =
          heat_index(m.field.values[static_cast<size_t>(r) * m.field.cols + c], lo, hi);
      EXPECT_NEAR(got, want, 12) << "cell " << r << "," << c;
      indices.insert(got);
      ++checked;
    }
  }
  EXPECT_GT(checked, 900);
  // The whole range of the scale appears: both ends and many steps between.
  EXPECT_LE(*indices.begin(), 8);
  EXPECT_GE(*indices.rbegin(), 240);
  EXPECT_GT(indices.size(), 100u);
  // The colour scale in the status panel goes from the top colour to the bottom one.
  bool top = false;
  bool bottom = false;
  for (int y = 0; y < frame.rows; ++y) {
    for (int x = o.view_px; x < o.view_px + 60; ++x) {
      const cv::Vec3b px = frame.at<cv::Vec3b>(y, x);
      top = top || px == heat_colour(255);
      bottom = bottom || px == heat_colour(0);
    }
  }
  EXPECT_TRUE(top && bottom);
}

// A 3x3 grid of 1 m cells whose only arrow (centre cell) shows -grad of U = gx x + gy y.
FieldGrid linear_field(float gx, float gy) {
  FieldGrid g;
  g.origin = GridOrigin::kViewer;
  g.rows = 3;
  g.cols = 3;
  g.x_min_m = 0.5f;
  g.y_min_m = -1.5f;
  g.cell_m = 1.0f;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const float x = g.x_min_m + (static_cast<float>(c) + 0.5f);
      const float y = g.y_min_m + (static_cast<float>(r) + 0.5f);
      g.values.push_back(gx * x + gy * y);
    }
  }
  return g;
}

TEST(Render, DescentArrowPointsDownhill) {
  RenderOptions o = only(&RenderOptions::gradient);
  o.arrow_every_cells = 2;
  const ViewTransform t(o);
  for (const cv::Point2f& grad :
       {cv::Point2f(1, 0), cv::Point2f(0, 1), cv::Point2f(-1, 1), cv::Point2f(0.5f, -1)}) {
    ViewModel m;
    m.field = linear_field(grad.x, grad.y);
    const cv::Mat frame = render_view(m, o);
    const std::vector<cv::Point> px =
        pixels_of(frame(cv::Rect(0, 0, o.view_px, o.view_px)), colour::kGradient);
    ASSERT_GT(px.size(), 20u);
    // The head adds pixels at the downhill end: their mean offset from the arrow's centre,
    // projected on the expected descent direction, is positive and dominates the
    // projection across it.
    const cv::Point2f centre = t.to_pixel(2.0f, 0.0f);
    const cv::Point2f descent_px = t.to_pixel(2.0f - grad.x, -grad.y) - centre;
    const cv::Point2f d = descent_px * (1.0f / static_cast<float>(cv::norm(descent_px)));
    const cv::Point2f n(-d.y, d.x);
    float along = 0.0f;
    float across = 0.0f;
    for (const cv::Point& p : px) {
      const cv::Point2f q = cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y)) - centre;
      along += q.dot(d);
      across += q.dot(n);
    }
    along /= static_cast<float>(px.size());
    across /= static_cast<float>(px.size());
    EXPECT_GT(along, 3.0f) << "grad " << grad;
    EXPECT_LT(std::fabs(across), 0.5f * along)
        << "grad " << grad << " along " << along << " across " << across;
  }
}

TEST(Render, YawArrowPointsAlongTheSetPoint) {
  const RenderOptions o = only(&RenderOptions::yaw_arrow);
  const ViewTransform t(o);
  const cv::Point2f origin = t.to_pixel(0.0f, 0.0f);
  for (float yaw : {0.0f, 0.5f, -1.0f, 1.2f}) {
    ViewModel m;
    m.yaw = pasillo::msg::YawCommand();
    m.yaw->yaw_rad(yaw);
    m.yaw->source("nav-a");
    const cv::Mat frame = render_view(m, o);
    const std::vector<cv::Point> px = pixels_of(frame, colour::kYaw);
    ASSERT_FALSE(px.empty());
    // The farthest green pixel is the tip: along yaw, yaw_arrow_m from the vehicle.
    cv::Point2f tip = origin;
    for (const cv::Point& p : px) {
      const cv::Point2f q(static_cast<float>(p.x), static_cast<float>(p.y));
      if (cv::norm(q - origin) > cv::norm(tip - origin)) tip = q;
    }
    const cv::Point2f tip_m = t.to_metres(tip.x, tip.y);
    EXPECT_NEAR(std::atan2(tip_m.y, tip_m.x), yaw, 0.05f) << "yaw " << yaw;
    EXPECT_NEAR(std::hypot(tip_m.x, tip_m.y), o.yaw_arrow_m, 0.1f) << "yaw " << yaw;
  }
}

TEST(Render, NdGapsAndChosenPointWhereTheNavigatorPutsThem) {
  const ViewModel m = corridor_model();
  const pasillo::msg::NavTelemetry& nav = *m.telemetry;
  ASSERT_GE(nav.gaps().size(), 2u) << "the obstacle corridor has gaps on both sides";
  ASSERT_GE(nav.chosen_gap(), 0);
  const RenderOptions o;
  const cv::Mat frame = render_view(m, o);
  save(frame, "nd");
  const ViewTransform t(o);
  for (const pasillo::msg::NavGap& g : nav.gaps()) {
    const cv::Scalar& c = g.candidate() ? colour::kGap : colour::kGapNarrow;
    for (const pasillo::msg::Point2& end : {g.end_lo(), g.end_hi()}) {
      // The end point's ring (radius 5 px) has the gap's colour.
      EXPECT_TRUE(colour_near(frame, t.to_pixel(end.x_m(), end.y_m()), c, 7))
          << "gap end (" << end.x_m() << ", " << end.y_m() << ")";
    }
  }
  const cv::Point2f chosen = t.to_pixel(nav.chosen_point().x_m(), nav.chosen_point().y_m());
  EXPECT_TRUE(colour_near(frame, chosen, colour::kChosen, 0));
  // Magenta only near the chosen point and on the line to it.
  for (const cv::Point& p : pixels_of(frame, colour::kChosen)) {
    const cv::Point2f q(static_cast<float>(p.x), static_cast<float>(p.y));
    const cv::Point2f o2 = t.to_pixel(0.0f, 0.0f);
    const cv::Point2f d = chosen - o2;
    const float along = (q - o2).dot(d) / d.dot(d);
    const float across = static_cast<float>(std::fabs((q - o2).cross(d)) / cv::norm(d));
    EXPECT_TRUE(cv::norm(q - chosen) <= 8.0 ||
                (along >= -0.01f && along <= 1.01f && across <= 1.5f))
        << "stray magenta at " << p;
  }
}

TEST(Render, ScanPointsAreWhiteWhereTheReadingsAre) {
  const ViewModel m = corridor_model();
  const RenderOptions o;
  const cv::Mat frame = render_view(m, o);
  const ViewTransform t(o);
  const sensor_msgs::msg::LaserScan& s = *m.scan;
  int usable = 0;
  int white = 0;
  for (size_t i = 0; i < s.ranges().size(); ++i) {
    const float r = s.ranges()[i];
    if (!std::isfinite(r) || r > o.view_radius_m) continue;
    const float a = s.angle_min() + static_cast<float>(i) * s.angle_increment();
    ++usable;
    if (colour_near(frame, t.to_pixel(r * std::cos(a), r * std::sin(a)), colour::kScan, 1)) ++white;
  }
  ASSERT_GT(usable, 300);
  // Overlays drawn later (gap rings, chosen point) may cover a few points.
  EXPECT_GE(white, usable * 95 / 100) << white << " of " << usable;
}

TEST(Render, FirmwareObstaclesAreDrawnWhereReported) {
  // Standalone mode: no scan topic, the firmware's summary and its obstacle points.
  ViewModel m;
  pasillo::msg::NavTelemetry nav;
  nav.source("firmware");
  nav.yaw_rad(0.2f);
  nav.chosen_gap(-1);
  const float pts[][2] = {{1.5f, 0.3f}, {0.9f, -1.2f}, {-0.4f, 2.0f}};
  for (const auto& p : pts) {
    pasillo::msg::Point2 q;
    q.x_m(p[0]);
    q.y_m(p[1]);
    nav.obstacles().push_back(q);
  }
  m.telemetry = nav;
  const RenderOptions o = only(&RenderOptions::obstacles);
  const cv::Mat frame = render_view(m, o);
  save(frame, "firmware_obstacles");
  const ViewTransform t(o);
  for (const auto& p : pts) {
    EXPECT_TRUE(colour_near(frame, t.to_pixel(p[0], p[1]), colour::kObstacle, 0)) << p[0];
  }
  // Nothing else is crimson: each point is a disc of radius 6 px (113 pixels at most).
  const size_t crimson = pixels_of(frame, colour::kObstacle).size();
  EXPECT_GT(crimson, 3u * 80u);
  EXPECT_LE(crimson, 3u * 113u);
}

TEST(Render, NavigatorGridIsDrawnAsSent) {
  ViewModel m;
  m.scan = test::laser_scan(test::obstacle_corridor());
  m.telemetry = test::navigate(*m.scan, core::Method::kPotential, true);
  ASSERT_GT(m.telemetry->grid().rows(), 0) << "the navigator attached its grid";
  ASSERT_TRUE(grid_from_telemetry(m.telemetry->grid(), &m.field));
  EXPECT_EQ(m.field.origin, GridOrigin::kNavigator);
  // The viewer's own evaluation is the same field (same core, same config).
  FieldGrid own;
  FieldEstimator estimator{core::PotentialFieldConfig{}};
  ASSERT_TRUE(estimator.estimate(*m.scan, m.telemetry->axis_angle_rad(), &own));
  ASSERT_EQ(own.values.size(), m.field.values.size());
  for (size_t i = 0; i < own.values.size(); ++i) {
    ASSERT_NEAR(own.values[i], m.field.values[i], 1e-4f) << i;
  }
  const cv::Mat frame = render_view(m, RenderOptions{});
  save(frame, "potential");
  EXPECT_FALSE(pixels_of(frame, colour::kYaw).empty());
}

TEST(Render, NonFiniteValuesAreSkippedNotDrawn) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  ViewModel m = corridor_model();
  m.field.values[10] = nan;
  m.field.values[20] = inf;
  m.scan->ranges()[5] = nan;
  m.scan->ranges()[6] = inf;
  m.telemetry->axis_angle_rad(nan);
  m.telemetry->chosen_point().x_m(nan);
  m.telemetry->gaps()[0].end_lo().y_m(inf);
  m.yaw = pasillo::msg::YawCommand();
  m.yaw->yaw_rad(nan);
  const cv::Mat frame = render_view(m, RenderOptions{});
  ASSERT_EQ(frame.size(), frame_size(RenderOptions{}));
  EXPECT_TRUE(pixels_of(frame, colour::kAxis).empty());
  EXPECT_TRUE(pixels_of(frame, colour::kChosen).empty());
  EXPECT_TRUE(pixels_of(frame, colour::kYaw).empty());
  EXPECT_FALSE(pixels_of(frame, colour::kScan).empty());
  // A scan whose angles are not finite draws no point.
  m.scan->angle_increment(nan);
  m.scan->angle_min(nan);
  EXPECT_TRUE(pixels_of(render_view(m, only(&RenderOptions::scan)), colour::kScan).empty());
}

TEST(FieldGrid, InconsistentNavigatorGridIsRefused) {
  pasillo::msg::PotentialGrid g;
  g.rows(10);
  g.cols(10);
  g.cell_m(0.1f);
  g.values(std::vector<float>(99, 0.0f));
  FieldGrid out;
  out.rows = 3;
  EXPECT_FALSE(grid_from_telemetry(g, &out));
  EXPECT_TRUE(out.empty());
  g.values(std::vector<float>(100, 1.0f));
  EXPECT_TRUE(grid_from_telemetry(g, &out));
  EXPECT_FALSE(out.empty());
}

TEST(Render, WorldPanelShowsWallsTrajectoryAndVehicle) {
  ViewModel m;
  pasillo::msg::SimWorld w;
  w.scenario("gallery");
  pasillo::msg::SimSegment wall;
  wall.a().x_m(0.0f);
  wall.a().y_m(-1.5f);
  wall.b().x_m(20.0f);
  wall.b().y_m(-1.5f);
  w.walls().push_back(wall);
  wall.a().y_m(1.5f);
  wall.b().y_m(1.5f);
  w.walls().push_back(wall);
  w.footprint_radius_m(0.35f);
  m.world = w;
  for (int i = 0; i < 50; ++i) m.trajectory.push_back(WorldPoint{0.2 * i, 0.3 * std::sin(0.2 * i)});
  pasillo::msg::SimState s;
  s.x_m(9.8);
  s.y_m(0.0);
  s.scenario("gallery");
  m.sim = s;
  RenderOptions o;
  const cv::Mat no_world = render_view(m, o);
  o.world_panel = true;
  const cv::Mat frame = render_view(m, o);
  save(frame, "world");
  EXPECT_EQ(frame.cols, no_world.cols + o.world_px);
  const cv::Mat panel = frame(cv::Rect(o.view_px + o.panel_px, 0, o.world_px, frame.rows));
  EXPECT_GT(pixels_of(panel, colour::kFootprint).size(), 10u) << "vehicle footprint";
  // The trajectory (anti-aliased yellow) crosses the panel from left to right.
  int columns_with_trajectory = 0;
  for (int x = 0; x < panel.cols; ++x) {
    for (int y = 0; y < panel.rows; ++y) {
      const cv::Vec3b p = panel.at<cv::Vec3b>(y, x);
      if (p[0] < 60 && p[1] > 200 && p[2] > 200) {
        ++columns_with_trajectory;
        break;
      }
    }
  }
  EXPECT_GT(columns_with_trajectory, panel.cols / 3);
}

TEST(Render, StatusPanelChangesWithEveryTopic) {
  ViewModel m = corridor_model();
  const RenderOptions o;
  const cv::Rect panel(o.view_px, 0, o.panel_px, o.view_px);
  const cv::Mat base = render_view(m, o)(panel).clone();
  pasillo::msg::FirmwareTelemetry f;
  f.pulse_us(1520);
  m.firmware = f;
  const cv::Mat with_firmware = render_view(m, o)(panel).clone();
  EXPECT_GT(cv::norm(base, with_firmware, cv::NORM_L1), 0.0);
  pasillo::msg::LinkStatus l;
  l.transport("xbee");
  l.yaw_owner_source("nav-a");
  m.link = l;
  EXPECT_GT(cv::norm(with_firmware, render_view(m, o)(panel), cv::NORM_L1), 0.0);
}

TEST(Render, StaleTopicsAreMarked) {
  ViewModel m = corridor_model();
  pasillo::msg::FirmwareTelemetry f;
  f.pulse_us(1520);
  m.firmware = f;
  const RenderOptions o;
  const cv::Rect panel(o.view_px, 0, o.panel_px, o.view_px);
  m.ages.firmware_s = 0.2;
  m.ages.telemetry_s = 0.1;
  const cv::Mat fresh = render_view(m, o)(panel).clone();
  m.ages.firmware_s = 0.2 + kStaleAfterS;
  const cv::Mat stale_firmware = render_view(m, o)(panel).clone();
  EXPECT_GT(cv::norm(fresh, stale_firmware, cv::NORM_L1), 0.0);
  // Only the firmware / link section changed: the navigator section (top) is the same.
  const cv::Rect top(0, 0, o.panel_px, 200);
  EXPECT_EQ(cv::norm(fresh(top), stale_firmware(top), cv::NORM_L1), 0.0);
  m.ages.telemetry_s = 5.0;
  EXPECT_GT(cv::norm(stale_firmware(top), render_view(m, o)(panel)(top), cv::NORM_L1), 0.0);
}

// The health section reads rt/diagnostics (DiagnosticsMonitor's snapshot): a node's row
// changes with its level, and a WARN row is drawn in the WARN colour (yellow).
TEST(Render, StatusPanelShowsEveryNodesHealthFromDiagnostics) {
  ViewModel m = corridor_model();
  const RenderOptions o;
  const cv::Rect panel(o.view_px, 0, o.panel_px, o.view_px);
  const cv::Mat none = render_view(m, o)(panel).clone();
  diagnostics::StatusSnapshot rate{"laser: scan rate",
                                   diagnostics::Level::kOk,
                                   diagnostics::Level::kOk,
                                   "9.9 Hz",
                                   "H0",
                                   {},
                                   0.2};
  m.health.push_back(diagnostics::NodeSnapshot{"laser", diagnostics::Level::kOk, 0.2, {rate}});
  const cv::Mat ok = render_view(m, o)(panel).clone();
  EXPECT_GT(cv::norm(none, ok, cv::NORM_L1), 0.0);
  m.health[0].level = diagnostics::Level::kWarn;
  m.health[0].statuses[0].level = diagnostics::Level::kWarn;
  m.health[0].statuses[0].message = "rate too low: 4.0 Hz";
  const cv::Mat warn = render_view(m, o)(panel).clone();
  EXPECT_GT(cv::norm(ok, warn, cv::NORM_L1), 0.0);
  auto count_colour = [](const cv::Mat& img, const cv::Vec3b& c) {
    int n = 0;
    for (int r = 0; r < img.rows; ++r) {
      for (int col = 0; col < img.cols; ++col) {
        const cv::Vec3b p = img.at<cv::Vec3b>(r, col);
        if (std::abs(p[0] - c[0]) < 20 && std::abs(p[1] - c[1]) < 20 && std::abs(p[2] - c[2]) < 20)
          ++n;
      }
    }
    return n;
  };
  const cv::Vec3b yellow(40, 200, 240);
  EXPECT_GT(count_colour(warn, yellow), count_colour(ok, yellow) + 20);
  // A recording's frame has no live health to show.
  m.playback = Playback{};
  const cv::Mat played = render_view(m, o)(panel).clone();
  EXPECT_EQ(count_colour(played, yellow), count_colour(none, yellow));
}

// A frame of a recording depends on the recording only: the wall-clock figures (frame
// rate, render time) are not drawn, the playback is, and the keys are the playback keys.
TEST(Render, PlaybackFramesShowThePlaybackNotTheWallClock) {
  ViewModel m = corridor_model();
  const RenderOptions o;
  const cv::Size size = frame_size(o);
  m.stats.render_fps = 9.7;
  m.stats.render_ms = 4.2;
  const cv::Mat live = render_view(m, o);
  m.stats.render_ms = 12.9;
  EXPECT_GT(cv::norm(live, render_view(m, o), cv::NORM_L1), 0.0) << "live shows its render time";
  Playback p;
  p.position_s = 3.0;
  p.duration_s = 9.8;
  p.messages = 93;
  p.total = 300;
  m.playback = p;
  const cv::Mat bag = render_view(m, o);
  m.stats.render_fps = 31.0;
  m.stats.render_ms = 1.5;
  EXPECT_EQ(cv::norm(bag, render_view(m, o), cv::NORM_L1), 0.0) << "no wall-clock figure drawn";
  m.playback->paused = true;
  const cv::Mat paused = render_view(m, o);
  EXPECT_GT(cv::norm(bag, paused, cv::NORM_L1), 0.0) << "PAUSED shown";
  // The robot view is the live one; the key lines under it are not.
  const cv::Rect view(0, 0, o.view_px, o.view_px);
  EXPECT_EQ(cv::norm(live(view), bag(view), cv::NORM_L1), 0.0);
  const cv::Rect keys(0, o.view_px, o.view_px, size.height - o.view_px);
  EXPECT_GT(cv::norm(live(keys), bag(keys), cv::NORM_L1), 0.0);
}

}  // namespace
}  // namespace viewer
}  // namespace pasillo
