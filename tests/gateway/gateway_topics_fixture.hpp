// The DDS side of the gateway's process tests: a loopback domain with
// samplers of what the gateway publishes (rt/link_status,
// rt/firmware_telemetry, rt/nav_telemetry), writers of what it takes
// (rt/yaw_cmd, rt/laser_cmd), a yaw publisher thread, per-test temporary
// path names, and the pasillo-gateway process itself (PASILLO_GATEWAY, a
// compile definition of the test). Fixtures derive from it and add their far
// end of the link.
#ifndef PASILLO_TESTS_GATEWAY_GATEWAY_TOPICS_FIXTURE_HPP
#define PASILLO_TESTS_GATEWAY_GATEWAY_TOPICS_FIXTURE_HPP

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/conversions.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "tests/kit/loopback_domain.hpp"

namespace pasillo {
namespace test {

class GatewayTopicsTest : public ::testing::Test {
 protected:
  using SteadyClock = std::chrono::steady_clock;

  /// `participant`: this test's participant name; `source`: YawCommand.source it writes.
  GatewayTopicsTest(std::string participant, std::string source)
      : participant_(std::move(participant)), source_(std::move(source)) {}

  void SetUp() override {
    domain_ = std::make_unique<kit::LoopbackDomain>(participant_);
    status_ = domain_->sample<pasillo::msg::LinkStatusPubSubType>("rt/link_status", "telemetry");
    telemetry_ = domain_->sample<pasillo::msg::FirmwareTelemetryPubSubType>("rt/firmware_telemetry",
                                                                            "telemetry");
    nav_ = domain_->sample<pasillo::msg::NavTelemetryPubSubType>("rt/nav_telemetry", "telemetry");
    yaw_writer_ = domain_->writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
    laser_writer_ =
        domain_->writer<pasillo::msg::LaserCommandPubSubType>("rt/laser_cmd", "command");
  }

  /// "<TempDir><prefix>-<pid>-<test name>": a path prefix of this test alone.
  static std::string temp_base(const std::string& prefix) {
    return ::testing::TempDir() + prefix + "-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }

  /// Starts pasillo-gateway with `args` on this domain and waits until it reads rt/yaw_cmd.
  void start_gateway(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {PASILLO_GATEWAY};
    argv.insert(argv.end(), args.begin(), args.end());
    gateway_ = std::make_unique<kit::ChildProcess>(argv, domain_->env());
    ASSERT_TRUE(kit::LoopbackDomain::wait_matched(yaw_writer_, 1, 20.0)) << gateway_->stderr_text();
  }

  /// A navigator's command with this yaw and sequence number.
  pasillo::msg::YawCommand command(float yaw, uint32_t seq) const {
    pasillo::msg::YawCommand c;
    c.stamp(dds::now_time());
    c.yaw_rad(yaw);
    c.yaw_rate_limit_rad_s(3.0f);
    c.method(2);
    c.situation(2);
    c.source(source_);
    c.sequence_number(seq);
    return c;
  }
  /// Publishes `yaw` every `period_ms` on a thread until stop_publishing().
  void publish_every(float yaw, int period_ms) {
    stop_publishing();
    publishing_ = true;
    publisher_ = std::thread([this, yaw, period_ms] {
      uint32_t seq = 0;
      while (publishing_) {
        yaw_writer_->write(command(yaw, seq++));
        last_publish_ns_ = SteadyClock::now().time_since_epoch().count();
        std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
      }
    });
  }
  void stop_publishing() {
    publishing_ = false;
    if (publisher_.joinable()) publisher_.join();
  }
  SteadyClock::time_point last_publish() const {
    return SteadyClock::time_point(SteadyClock::duration(last_publish_ns_.load()));
  }
  std::optional<pasillo::msg::LinkStatus> last_status() { return status_->last(); }
  /// Waits until the latest rt/link_status satisfies `pred` [s].
  bool wait_status(const std::function<bool(const pasillo::msg::LinkStatus&)>& pred,
                   double timeout_s) {
    return kit::wait_until(
        [&] {
          auto s = status_->last();
          return s && pred(*s);
        },
        timeout_s);
  }

  kit::ShmGuard shm_;
  std::unique_ptr<kit::LoopbackDomain> domain_;
  std::shared_ptr<kit::Sampler<pasillo::msg::LinkStatusPubSubType>> status_;
  std::shared_ptr<kit::Sampler<pasillo::msg::FirmwareTelemetryPubSubType>> telemetry_;
  std::shared_ptr<kit::Sampler<pasillo::msg::NavTelemetryPubSubType>> nav_;
  dds::Writer<pasillo::msg::YawCommandPubSubType>* yaw_writer_ = nullptr;
  dds::Writer<pasillo::msg::LaserCommandPubSubType>* laser_writer_ = nullptr;
  std::unique_ptr<kit::ChildProcess> gateway_;

 private:
  std::string participant_;
  std::string source_;
  std::atomic<bool> publishing_{false};
  std::atomic<SteadyClock::rep> last_publish_ns_{0};
  std::thread publisher_;
};

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_GATEWAY_GATEWAY_TOPICS_FIXTURE_HPP
