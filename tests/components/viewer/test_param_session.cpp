// ParamSession against a ParamServer in one process over a loopback domain: the
// viewer's loop calls it and it never waits (every call returns within a bound far
// below a frame even while no node answers); it lists the followed node once it
// answers, sends a + step as a set, takes the reply, is told of the change by the
// node's event and lists again; another node's events change nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>

#include "components/common/dds/logging.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/params/param_server.hpp"
#include "components/viewer/param_session.hpp"
#include "core/nav/navigator.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace viewer {
namespace {

using Clock = std::chrono::steady_clock;

class ParamSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::make_unique<kit::LoopbackDomain>("test-param-session");
    domain_->node().make_reader<dds::ParamEventsTopic>(
        [this](const pasillo::msg::ParamEvent& e, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          events_.push_back(e);
        });
    client_ = std::make_unique<params::ParamClient>(domain_->node(), "pasillo-viewer-test");
    session_ = std::make_unique<ParamSession>(*client_, dds::make_logger("test-session"));
  }
  void TearDown() override {
    domain_.reset();  // the Node first: its readers call into the server and this test
    server_.reset();
    EXPECT_TRUE(shm_.new_files().empty());
  }
  void start_server() {
    params::ParamServerOptions options;
    options.node = "nav_a";
    options.table = &core::kNavigatorParams;
    params::ParamHooks<core::NavigatorConfig> hooks;
    hooks.validate = [](const core::NavigatorConfig& c) { return c.validate(); };
    hooks.apply = [](const core::NavigatorConfig&) {};
    server_ = std::make_unique<params::ParamServer>(
        domain_->node(), options, core::NavigatorConfig{}, hooks, dds::make_logger("test-server"));
  }
  // Runs the loop as the viewer does (events, then poll) until done() or timeout_s [s];
  // the longest single call is kept.
  template <class Done>
  bool loop_until(Done done, double timeout_s) {
    const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(timeout_s));
    while (Clock::now() < end) {
      const Clock::time_point t0 = Clock::now();
      std::vector<pasillo::msg::ParamEvent> events;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        events.swap(events_);
      }
      for (const auto& e : events) session_->take_event(e, t0);
      session_->poll(t0);
      longest_ = std::max(longest_, Clock::now() - t0);
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  kit::ShmGuard shm_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::unique_ptr<params::ParamServer> server_;
  std::unique_ptr<params::ParamClient> client_;
  std::unique_ptr<ParamSession> session_;
  std::mutex mutex_;
  std::vector<pasillo::msg::ParamEvent> events_;
  Clock::duration longest_{};
};

TEST_F(ParamSessionTest, NeverWaitsListsStepsAndFollowsTheEvents) {
  session_->follow("nav_a", Clock::now());
  // Nobody serves nav_a yet: the list is re-sent, nothing is shown, nothing waits.
  EXPECT_FALSE(loop_until([] { return false; }, 1.5));
  EXPECT_TRUE(session_->view().params.empty());
  EXPECT_TRUE(session_->view().waiting);
  EXPECT_EQ(session_->view().status, "");
  start_server();
  ASSERT_TRUE(loop_until([&] { return !session_->view().params.empty(); }, 30.0))
      << "the re-sent list was answered";
  EXPECT_EQ(session_->view().params.size(), tuned_keys().size());
  EXPECT_EQ(session_->view().params[0].value, "2.5");

  session_->step(1, Clock::now());
  EXPECT_TRUE(session_->view().waiting);
  session_->step(1, Clock::now());  // one set out at a time
  EXPECT_NE(session_->view().status.find("waiting for nav_a's reply"), std::string::npos);
  ASSERT_TRUE(loop_until(
      [&] { return session_->view().status.find("accepted") != std::string::npos; }, 30.0));
  EXPECT_EQ(session_->view().status, "safety_radius_m 2.5 -> 2.7 accepted");
  EXPECT_EQ(session_->view().params[0].value, "2.7");
  EXPECT_EQ(server_->changes_applied(), 1u);
  // Its event comes back: a list goes out and is answered with the same value.
  ASSERT_TRUE(loop_until([&] { return !session_->view().waiting; }, 30.0));
  EXPECT_EQ(session_->view().params[0].value, "2.7");

  // Another node's event is not ours.
  pasillo::msg::ParamEvent other;
  other.node("nav_b");
  session_->take_event(other, Clock::now());
  EXPECT_FALSE(session_->view().waiting);
  EXPECT_LT(std::chrono::duration<double>(longest_).count(), 0.1)
      << "a call of the viewer's loop took as long as frames";
}

}  // namespace
}  // namespace viewer
}  // namespace pasillo
