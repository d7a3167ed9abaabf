// The viewer's tuning without DDS: steps from the table's ranges, the tuned keys taken
// from a list reply, a + / - press as the set it asks for (never clamped), replies and
// events as the status line and values, and the box drawn in the robot view.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "components/viewer/param_tuner.hpp"
#include "components/viewer/render.hpp"

namespace pasillo {
namespace viewer {
namespace {

pasillo::msg::ParamDescription description(const std::string& key, const std::string& value,
                                           const std::string& range) {
  pasillo::msg::ParamDescription d;
  d.key(key);
  d.value(value);
  d.range(range);
  d.unit("m");
  return d;
}

pasillo::msg::ParamReply list_reply() {
  pasillo::msg::ParamReply r;
  r.accepted(true);
  r.node("nav_a");
  r.params().push_back(description("method", "nd", "axis | potential | nd"));
  r.params().push_back(description("nd.margin_m", "0.1", "[0, 2]"));
  r.params().push_back(description("safety_radius_m", "19.8", "(0, 20]"));
  r.params().push_back(description("nd.security_distance_m", "0.8", "[0, 5]; 0 = off"));
  return r;
}

TEST(ParamTuner, StepsComeFromTheRange) {
  EXPECT_DOUBLE_EQ(step_for_range("(0, 20]"), 0.2);
  EXPECT_DOUBLE_EQ(step_for_range("[0, 5]; 0 = off"), 0.05);
  EXPECT_DOUBLE_EQ(step_for_range("[0, 2]"), 0.02);
  EXPECT_DOUBLE_EQ(step_for_range("[0, 10]"), 0.1);
  EXPECT_NEAR(step_for_range("[0, 3.14159]"), 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(step_for_range("true | false"), 0.01);
  EXPECT_EQ(stepped_text(19.8, 0.2, 1), "20");
  EXPECT_EQ(stepped_text(20.0, 0.2, 1), "20.2");
  EXPECT_EQ(stepped_text(0.8, 0.05, -1), "0.75");
  EXPECT_EQ(stepped_text(0.0, 0.02, -1), "-0.02") << "not clamped: the node refuses";
  EXPECT_EQ(stepped_text(0.02, 0.02, -1), "0");
}

TEST(ParamTuner, ListKeepsTheTunedKeysInOrder) {
  ParamTuner t;
  EXPECT_FALSE(t.step(1)) << "no node yet";
  EXPECT_TRUE(t.follow("nav_a"));
  EXPECT_FALSE(t.follow("nav_a"));
  EXPECT_FALSE(t.step(1)) << "not listed yet";
  t.take_list(list_reply());
  const TuningView& v = t.view();
  ASSERT_EQ(v.params.size(), 3u);
  EXPECT_EQ(v.params[0].key, "safety_radius_m");
  EXPECT_EQ(v.params[1].key, "nd.security_distance_m");
  EXPECT_EQ(v.params[2].key, "nd.margin_m");
  EXPECT_DOUBLE_EQ(v.params[0].step, 0.2);
  EXPECT_EQ(v.selected, 0u);
  t.select(-1);
  EXPECT_EQ(t.view().selected, 2u);
  t.select(1);
  t.select(1);
  EXPECT_EQ(t.view().selected, 1u);
  t.take_list(list_reply());
  EXPECT_EQ(t.view().selected, 1u) << "a re-list keeps the selected key";
}

TEST(ParamTuner, StepAsksTheSetAndRepliesSetTheStatus) {
  ParamTuner t;
  t.follow("nav_a");
  t.take_list(list_reply());
  std::optional<ParamChangeRequest> c = t.step(1);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->key, "safety_radius_m");
  EXPECT_EQ(c->old_value, "19.8");
  EXPECT_EQ(c->new_value, "20");
  pasillo::msg::ParamReply ok;
  ok.accepted(true);
  ok.params().push_back(description("safety_radius_m", "20", "(0, 20]"));
  t.take_set(*c, ok);
  EXPECT_EQ(t.view().params[0].value, "20");
  EXPECT_EQ(t.view().status, "safety_radius_m 19.8 -> 20 accepted");
  EXPECT_FALSE(t.view().refused);
  c = t.step(1);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->new_value, "20.2");
  pasillo::msg::ParamReply no;
  no.accepted(false);
  no.reason("safety_radius_m: must be in (0, 20] m, got '20.2'");
  t.take_set(*c, no);
  EXPECT_EQ(t.view().status, "refused: safety_radius_m: must be in (0, 20] m, got '20.2'");
  EXPECT_TRUE(t.view().refused);
  EXPECT_EQ(t.view().params[0].value, "20");
}

TEST(ParamTuner, EventsOfTheNodeUpdateTheValues) {
  ParamTuner t;
  t.follow("nav_a");
  t.take_list(list_reply());
  pasillo::msg::ParamEvent e;
  e.node("nav_b");
  pasillo::msg::ParamChange change;
  change.key("nd.margin_m");
  change.old_value("0.1");
  change.new_value("0.2");
  e.changes().push_back(change);
  e.who("pasillo-param-1");
  EXPECT_FALSE(t.take_event(e, "viewer")) << "another node";
  e.node("nav_a");
  EXPECT_TRUE(t.take_event(e, "viewer"));
  EXPECT_EQ(t.view().params[2].value, "0.2");
  EXPECT_EQ(t.view().status, "nd.margin_m 0.1 -> 0.2 by pasillo-param-1");
  t.no_reply("list", 10.0);
  EXPECT_EQ(t.view().status, "no reply from nav_a to list in 10 s");
  EXPECT_TRUE(t.follow("nav_b"));
  EXPECT_TRUE(t.view().params.empty()) << "a new node starts empty";
}

TEST(ParamTuner, TheBoxIsDrawnInTheRobotViewOnly) {
  ParamTuner t;
  t.follow("nav_a");
  t.take_list(list_reply());
  ViewModel model;
  const RenderOptions options;
  const cv::Mat plain = render_view(model, options);
  ParamTuner silent;
  silent.follow("nav_b");  // no reply yet, no key pressed: nothing drawn
  model.tuning = silent.view();
  EXPECT_EQ(cv::norm(plain, render_view(model, options), cv::NORM_INF), 0.0);
  model.tuning = t.view();
  const cv::Mat tuned = render_view(model, options);
  cv::Mat diff;
  cv::absdiff(plain, tuned, diff);
  cv::Mat grey;
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  const cv::Rect view(0, 0, options.view_px, options.view_px);
  EXPECT_GT(cv::countNonZero(grey(view)), 500) << "the box is drawn";
  EXPECT_EQ(cv::countNonZero(grey(cv::Rect(0, 0, options.view_px / 4, options.view_px))), 0)
      << "in the lower right corner only";
  EXPECT_EQ(cv::countNonZero(grey) - cv::countNonZero(grey(view)), 0) << "the panels unchanged";
}

}  // namespace
}  // namespace viewer
}  // namespace pasillo
