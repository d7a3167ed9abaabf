// ParamServer and ParamClient in one process over a loopback domain: list and get with
// values and descriptions, an accepted set applied once (a re-send is answered, not
// re-applied) and published on rt/param_events, refusals with their reason and nothing
// applied, requests to another node ignored (the client times out), and --save.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "components/common/config/config.hpp"
#include "components/common/dds/logging.hpp"
#include "components/common/params/param_client.hpp"
#include "components/common/params/param_server.hpp"
#include "core/nav/navigator.hpp"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace params {
namespace {

namespace op = pasillo::msg::ParamRequest_Constants;

class ParamServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::make_unique<kit::LoopbackDomain>("test-param-server");
    events_ = domain_->sample<pasillo::msg::ParamEventPubSubType>("rt/param_events", "events");
    yaml_ = ::testing::TempDir() + "param-server-" + std::to_string(::getpid()) + ".yaml";
    std::ofstream(yaml_) << "# tuned in the gallery\nnd:\n  margin_m: 0.1  # [m]\n";
    ParamServerOptions options;
    options.node = "nav_a";
    options.table = &core::kNavigatorParams;
    options.read_only = {{"method", "set by rt/nav_select"}};
    options.yaml_file = yaml_;
    ParamHooks<core::NavigatorConfig> hooks;
    hooks.validate = [](const core::NavigatorConfig& c) { return c.validate(); };
    hooks.apply = [this](const core::NavigatorConfig& c) {
      applied_ = c;
      ++applies_;
    };
    server_ = std::make_unique<ParamServer>(domain_->node(), options, core::NavigatorConfig{},
                                            hooks, dds::make_logger("test-params"));
    client_ = std::make_unique<ParamClient>(domain_->node(), "test-client");
  }
  void TearDown() override {
    client_.reset();
    domain_.reset();  // the Node first: its reader calls into the server
    server_.reset();
    std::remove(yaml_.c_str());
    EXPECT_TRUE(shm_.new_files().empty());
  }

  kit::ShmGuard shm_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::shared_ptr<kit::Sampler<pasillo::msg::ParamEventPubSubType>> events_;
  std::unique_ptr<ParamServer> server_;
  std::unique_ptr<ParamClient> client_;
  std::string yaml_;
  core::NavigatorConfig applied_;
  std::atomic<int> applies_{0};
};

TEST_F(ParamServerTest, ListsAndGetsTheRunningValues) {
  const auto list = client_->list("nav_a", 10.0);
  ASSERT_TRUE(list);
  EXPECT_TRUE(list->accepted());
  EXPECT_EQ(list->node(), "nav_a");
  EXPECT_EQ(list->params().size(), 37u);  // every leaf of kNavigatorParams
  EXPECT_EQ(list->params()[0].key(), "method");
  EXPECT_TRUE(list->params()[0].read_only());
  const auto get = client_->get("nav_a", {"nd.security_distance_m", "safety_radius_m"}, 10.0);
  ASSERT_TRUE(get);
  ASSERT_EQ(get->params().size(), 2u);
  EXPECT_EQ(get->params()[0].value(), "0.8");
  EXPECT_EQ(get->params()[0].range(), "[0, 5]; 0 = off");
  EXPECT_EQ(get->params()[1].value(), "2.5");
  const auto unknown = client_->get("nav_a", {"nd.bogus"}, 10.0);
  ASSERT_TRUE(unknown);
  EXPECT_FALSE(unknown->accepted());
  EXPECT_EQ(unknown->reason(), "nd.bogus: unknown key");
}

TEST_F(ParamServerTest, AnAcceptedSetIsAppliedOncePublishedAndSaved) {
  const auto reply = client_->set("nav_a", {{"nd.security_distance_m", "0.5"}}, true, 10.0);
  ASSERT_TRUE(reply);
  ASSERT_TRUE(reply->accepted()) << reply->reason();
  EXPECT_EQ(applies_.load(), 1);
  EXPECT_FLOAT_EQ(applied_.nd.security_distance_m, 0.5f);
  ASSERT_TRUE(events_->wait_for(1, 5.0));
  const pasillo::msg::ParamEvent event = *events_->last();
  EXPECT_EQ(event.node(), "nav_a");
  EXPECT_EQ(event.who(), "test-client");
  ASSERT_EQ(event.changes().size(), 1u);
  EXPECT_EQ(event.changes()[0].key(), "nd.security_distance_m");
  EXPECT_EQ(event.changes()[0].old_value(), "0.8");
  EXPECT_EQ(event.changes()[0].new_value(), "0.5");
  EXPECT_GT(event.stamp().sec(), 0);
  // The file: its comment and margin kept, the changed key added to its section.
  std::ifstream in(yaml_);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "# tuned in the gallery\nnd:\n  margin_m: 0.1  # [m]\n  security_distance_m: 0.5\n");
  // The same request again (a lost reply's re-send) is answered, not applied twice.
  pasillo::msg::ParamRequest again;
  again.request_id(reply->request_id());
  again.client("test-client");
  again.node("nav_a");
  again.op(op::OP_SET);
  again.keys({"nd.security_distance_m"});
  again.values({"0.7"});
  EXPECT_TRUE(server_->handle(again).accepted());
  EXPECT_EQ(applies_.load(), 1);
  EXPECT_EQ(client_->get("nav_a", {"nd.security_distance_m"}, 10.0)->params()[0].value(), "0.5");
}

TEST_F(ParamServerTest, RefusalsApplyNothingAndSayWhy) {
  auto reply =
      client_->set("nav_a", {{"nd.margin_m", "0.2"}, {"nd.security_distance_m", "9"}}, false, 10.0);
  ASSERT_TRUE(reply);
  EXPECT_FALSE(reply->accepted());
  EXPECT_EQ(reply->reason(), "nd.security_distance_m: must be in [0, 5] m, got '9'");
  reply = client_->set("nav_a", {{"method", "axis"}}, false, 10.0);
  EXPECT_EQ(reply->reason(), "method: read only: set by rt/nav_select");
  reply =
      client_->set("nav_a", {{"nd.vehicle_diameter_m", "5"}, {"nd.margin_m", "2"}}, false, 10.0);
  EXPECT_NE(reply->reason().find("refused as a whole: safety_radius_m"), std::string::npos);
  EXPECT_EQ(applies_.load(), 0);
  EXPECT_EQ(client_->get("nav_a", {"nd.margin_m"}, 10.0)->params()[0].value(), "0.1");
  EXPECT_EQ(events_->count(), 0u);
  // Another node's name: nobody answers.
  EXPECT_FALSE(client_->list("nav_b", 1.0));
}

}  // namespace
}  // namespace params
}  // namespace pasillo
