// DDS Security on the vehicle end (issue 7, section 2), with real processes:
// pasillo-gateway (secure, identity "gateway") on a pty to pasillo-firmware-host,
// whose yaw PWM log shows what the gateway made the vehicle do, and
// pasillo-laser (secure) on the URG emulator. (a) A participant without a valid
// identity (the plain loopback profile; a certificate of a rogue CA) receives
// nothing and matches nothing, and its rt/yaw_cmd never moves the PWM. (b) A
// valid identity without the right to write rt/yaw_cmd (operator, observer)
// cannot even create the writer, and permissions granting it signed by a rogue
// permissions CA are refused by the gateway. (c) The genuine navigators
// (companion and ground identities) do command the gateway. Every negative
// case ends with the positive control on the same processes, so that "nothing
// happened" is not a set-up that never worked.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <utility>

#include "components/common/dds/conversions.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LaserStatePubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "tests/security/gateway_rig.hpp"
#include "tests/security/security_material.hpp"
#include "tests/security/test_participant.hpp"

namespace pasillo {
namespace {

using sectest::pulse_for;
using sectest::TestParticipant;
using YawWriter = dds::Writer<pasillo::msg::YawCommandPubSubType>;
constexpr long kNeutralUs = 1500;

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Writes one yaw command every 50 ms from a thread until stopped or destroyed.
class YawPublisher {
 public:
  YawPublisher(YawWriter* writer, float yaw, std::string source) {
    thread_ = std::thread([this, writer, yaw, source] {
      uint32_t seq = 0;
      while (!stop_) {
        pasillo::msg::YawCommand c;
        c.stamp(dds::now_time());
        c.yaw_rad(yaw);
        c.yaw_rate_limit_rad_s(3.0f);
        c.method(2);
        c.situation(2);
        c.source(source);
        c.sequence_number(seq++);
        writer->write(c);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }
  ~YawPublisher() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// What a participant that must see nothing of the secure domain listens to. Its own
// rt/yaw_cmd writer matches its own reader (same participant), so rt/yaw_cmd samples
// count only when another writer sent them, and the yaw endpoints may match once each.
struct Eavesdropper {
  std::string source;
  std::atomic<size_t> others_yaw{0};
  std::shared_ptr<kit::Sampler<sensor_msgs::msg::LaserScanPubSubType>> scans;
  std::shared_ptr<kit::Sampler<pasillo::msg::LinkStatusPubSubType>> status;
  std::shared_ptr<kit::Sampler<pasillo::msg::FirmwareTelemetryPubSubType>> telemetry;
  std::shared_ptr<kit::Sampler<pasillo::msg::LaserStatePubSubType>> laser_state;
  dds::Reader<pasillo::msg::YawCommandPubSubType>* yaw_reader = nullptr;
  YawWriter* yaw_writer = nullptr;
  // Last, so destroyed first: its callbacks use the members above.
  std::unique_ptr<TestParticipant> participant;

  Eavesdropper(int domain, const std::string& identity, const std::string& security_dir,
               std::string own_source)
      : source(std::move(own_source)),
        participant(std::make_unique<TestParticipant>(domain, identity, security_dir)) {
    scans = participant->sample<sensor_msgs::msg::LaserScanPubSubType>("rt/scan", "sensor_data");
    status = participant->sample<pasillo::msg::LinkStatusPubSubType>("rt/link_status", "telemetry");
    telemetry = participant->sample<pasillo::msg::FirmwareTelemetryPubSubType>(
        "rt/firmware_telemetry", "telemetry");
    laser_state =
        participant->sample<pasillo::msg::LaserStatePubSubType>("rt/laser_state", "state");
    yaw_reader = participant->node().make_reader<pasillo::msg::YawCommandPubSubType>(
        "rt/yaw_cmd", "yaw_cmd",
        [this](const pasillo::msg::YawCommand& m, const eprosima::fastdds::dds::SampleInfo&) {
          if (m.source() != source) ++others_yaw;
        });
    yaw_writer = participant->writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  }
  /// Samples received from anyone else [samples].
  size_t received() const {
    return scans->count() + status->count() + telemetry->count() + laser_state->count() +
           others_yaw.load();
  }
  /// Matches with anyone else [endpoints].
  int matched() const {
    return scans->matched() + status->matched() + telemetry->matched() + laser_state->matched() +
           (yaw_reader->matched() - 1) + (yaw_writer->matched() - 1);
  }
};

class SecureAccess : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_THROW(material_ = sectest::material());
    domain_ = kit::fresh_domain_id();
    rig_ = std::make_unique<sectest::GatewayRig>(
        domain_, material_.genuine,
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    publishers_.clear();
    participants_.clear();
    if (rig_) {
      EXPECT_TRUE(rig_->stop()) << rig_->logs();
    }
    rig_.reset();
    EXPECT_TRUE(shm_.new_files().empty()) << "Fast DDS files left in /dev/shm";
  }

  TestParticipant& participant(const std::string& identity, const std::string& dir) {
    participants_.push_back(std::make_unique<TestParticipant>(domain_, identity, dir));
    return *participants_.back();
  }
  // The secure observer's view of the gateway (rt/link_status).
  void observe_gateway() {
    observer_ = &participant("observer", material_.genuine);
    status_ = observer_->sample<pasillo::msg::LinkStatusPubSubType>("rt/link_status", "telemetry");
  }
  // A genuine writer of rt/yaw_cmd, matched with the gateway; its match time [s].
  YawWriter* genuine_yaw_writer(const std::string& identity, double* match_s) {
    YawWriter* writer = participant(identity, material_.genuine)
                            .writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
    const double t0 = now_s();
    if (!kit::wait_until([&] { return writer->matched() >= 1; }, 40.0)) return nullptr;
    if (match_s != nullptr) *match_s = now_s() - t0;
    return writer;
  }
  // The gateway has taken no rt/yaw_cmd sample and the PWM stayed neutral since t0.
  void expect_gateway_untouched(double t0, const char* who) {
    ASSERT_TRUE(status_->wait_for(status_->count() + 2, 10.0)) << rig_->logs();
    const pasillo::msg::LinkStatus s = *status_->last();
    EXPECT_EQ(s.commands_received(), 0u) << who;
    EXPECT_EQ(s.yaw_owner_source(), "") << who;
    for (long p : rig_->pulses_since(t0)) EXPECT_EQ(p, kNeutralUs) << who << " moved the PWM";
  }
  // The positive control: the genuine navigator's command gives its pulse.
  void expect_genuine_control(YawWriter* navigator, const std::string& source) {
    const float yaw = 0.3f;
    const double t0 = now_s();
    publishers_.push_back(std::make_unique<YawPublisher>(navigator, yaw, source));
    ASSERT_TRUE(rig_->wait_pulse(pulse_for(yaw), t0, 20.0))
        << "the genuine navigator's command never reached the PWM\n"
        << rig_->logs();
    ASSERT_TRUE(kit::wait_until(
        [&] {
          auto s = status_->last();
          return s && s->yaw_owner_source() == source && s->commands_received() > 0;
        },
        10.0));
    std::printf(
        "[ figures  ] control: genuine navigator -> %ld us pulse %.0f ms after its first command\n",
        pulse_for(yaw), (now_s() - t0) * 1e3);
  }

  kit::ShmGuard shm_;
  sectest::Material material_;
  int domain_ = 0;
  std::unique_ptr<sectest::GatewayRig> rig_;
  std::vector<std::unique_ptr<YawPublisher>> publishers_;
  std::vector<std::unique_ptr<TestParticipant>> participants_;
  TestParticipant* observer_ = nullptr;
  std::shared_ptr<kit::Sampler<pasillo::msg::LinkStatusPubSubType>> status_;
};

TEST_F(SecureAccess, ParticipantsWithoutAValidIdentitySeeAndSendNothing) {
  ASSERT_TRUE(rig_->start(true)) << rig_->logs();
  observe_gateway();
  auto scans = observer_->sample<sensor_msgs::msg::LaserScanPubSubType>("rt/scan", "sensor_data");
  // Outsiders: the plain loopback profile, and a certificate of a CA nobody trusts.
  Eavesdropper plain(domain_, "outsider", "", "outsider");
  Eavesdropper rogue(domain_, "navigator", material_.rogue, "rogue-ca");
  double match_s = 0.0;
  YawWriter* navigator = genuine_yaw_writer("navigator", &match_s);
  ASSERT_NE(navigator, nullptr) << "the genuine navigator never matched the gateway\n"
                                << rig_->logs();
  // The secure domain works: the observer receives the laser's scans and the gateway's status.
  ASSERT_TRUE(scans->wait_for(3, 30.0)) << rig_->logs();
  ASSERT_TRUE(status_->wait_for(3, 20.0)) << rig_->logs();

  const double t0 = now_s();
  {
    YawPublisher from_plain(plain.yaw_writer, 0.5f, "outsider");
    YawPublisher from_rogue(rogue.yaw_writer, -0.5f, "rogue-ca");
    std::this_thread::sleep_for(std::chrono::seconds(3));
  }
  expect_gateway_untouched(t0, "an outsider");
  for (const Eavesdropper* e : {&plain, &rogue}) {
    EXPECT_EQ(e->received(), 0u);
    EXPECT_EQ(e->matched(), 0);
  }
  std::printf(
      "[ figures  ] genuine navigator matched the gateway after %.2f s; meanwhile the observer "
      "got %zu scans, %zu link status; outsiders (plain, rogue CA): %zu and %zu samples, %d and "
      "%d matches\n",
      match_s, scans->count(), status_->count(), plain.received(), rogue.received(),
      plain.matched(), rogue.matched());

  expect_genuine_control(navigator, "nav-genuine");
  // The genuine rt/yaw_cmd now flows; the outsiders still get none of it.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(plain.others_yaw.load() + rogue.others_yaw.load(), 0u);
  EXPECT_EQ(plain.received() + rogue.received(), 0u);
  EXPECT_TRUE(rig_->all_running()) << rig_->logs();
}

TEST_F(SecureAccess, ValidIdentityWithoutYawPermissionCannotCommandTheGateway) {
  ASSERT_TRUE(rig_->start(false)) << rig_->logs();
  observe_gateway();
  // Refused locally: neither the operator nor the observer may create a writer of rt/yaw_cmd.
  TestParticipant& op = participant("operator", material_.genuine);
  EXPECT_THROW(op.writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd"),
               dds::DdsError);
  EXPECT_THROW(observer_->writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd"),
               dds::DdsError);
  // ... although the operator is in: its rt/laser_cmd writer matches the gateway's reader.
  auto* laser_cmd = op.writer<pasillo::msg::LaserCommandPubSubType>("rt/laser_cmd", "command");
  ASSERT_TRUE(kit::wait_until([&] { return laser_cmd->matched() >= 1; }, 40.0)) << rig_->logs();

  // Forged: the genuine operator identity with permissions granting rt/yaw_cmd, signed by a
  // rogue permissions CA. Its own participant accepts them; the gateway must not.
  TestParticipant& forged = participant("operator", material_.forged);
  YawWriter* forged_writer = nullptr;
  ASSERT_NO_THROW(forged_writer =
                      forged.writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd"));
  double match_s = 0.0;
  YawWriter* navigator = genuine_yaw_writer("navigator", &match_s);
  ASSERT_NE(navigator, nullptr) << rig_->logs();
  ASSERT_TRUE(status_->wait_for(2, 20.0)) << rig_->logs();

  const double t0 = now_s();
  {
    YawPublisher from_forged(forged_writer, 0.5f, "forged-operator");
    std::this_thread::sleep_for(std::chrono::seconds(3));
  }
  EXPECT_EQ(forged_writer->matched(), 0);
  expect_gateway_untouched(t0, "the forged operator");
  std::printf(
      "[ figures  ] operator/observer rt/yaw_cmd writers refused locally; operator rt/laser_cmd "
      "matched; forged permissions: %d matches in 3 s after the genuine navigator matched "
      "(%.2f s)\n",
      forged_writer->matched(), match_s);

  expect_genuine_control(navigator, "nav-genuine");
  EXPECT_EQ(forged_writer->matched(), 0);
  EXPECT_TRUE(rig_->all_running()) << rig_->logs();
}

// The standby navigator of the ground PC (identity navigator_ground, a weaker writer)
// takes over when the companion board's navigator goes away. Its strength is set as
// NavigatorNode sets it, right after the writer is made: under the secure profile a
// strength raised after matching did not move the ownership (docs/SECURITY.md).
TEST_F(SecureAccess, GenuineNavigatorsOfBothHostsCommandTheGateway) {
  ASSERT_TRUE(rig_->start(false)) << rig_->logs();
  observe_gateway();
  TestParticipant& ground_participant = participant("navigator_ground", material_.genuine);
  YawWriter* ground =
      ground_participant.writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  eprosima::fastdds::dds::DataWriterQos qos;
  ASSERT_EQ(ground->get()->get_qos(qos), ReturnCode_t::RETCODE_OK);
  qos.ownership_strength().value = 5;
  ASSERT_EQ(ground->get()->set_qos(qos), ReturnCode_t::RETCODE_OK);
  double companion_match_s = 0.0;
  auto companion_participant =
      std::make_unique<TestParticipant>(domain_, "navigator", material_.genuine);
  YawWriter* companion =
      companion_participant->writer<pasillo::msg::YawCommandPubSubType>("rt/yaw_cmd", "yaw_cmd");
  const double m0 = now_s();
  ASSERT_TRUE(
      kit::wait_until([&] { return companion->matched() >= 1 && ground->matched() >= 1; }, 40.0))
      << rig_->logs();
  companion_match_s = now_s() - m0;

  // The companion owns rt/yaw_cmd; then the standby publishes too, and is not obeyed.
  const float companion_yaw = 0.3f, ground_yaw = -0.2f;
  double t0 = now_s();
  auto companion_pub = std::make_unique<YawPublisher>(companion, companion_yaw, "nav-companion");
  ASSERT_TRUE(rig_->wait_pulse(pulse_for(companion_yaw), t0, 20.0)) << rig_->logs();
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto s = status_->last();
        return s && s->yaw_owner_source() == "nav-companion" && s->yaw_owner_strength() == 10;
      },
      10.0))
      << rig_->logs();
  t0 = now_s();
  publishers_.push_back(std::make_unique<YawPublisher>(ground, ground_yaw, "nav-ground"));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_EQ(status_->last()->yaw_owner_source(), "nav-companion");
  EXPECT_EQ(rig_->pulses_since(t0).count(pulse_for(ground_yaw)), 0u) << "the standby took over";

  // The companion's navigator goes away: the ground standby takes over.
  t0 = now_s();
  companion_pub.reset();
  companion_participant.reset();
  ASSERT_TRUE(rig_->wait_pulse(pulse_for(ground_yaw), t0, 20.0)) << rig_->logs();
  ASSERT_TRUE(kit::wait_until(
      [&] {
        auto s = status_->last();
        return s && s->yaw_owner_source() == "nav-ground" && s->yaw_owner_strength() == 5;
      },
      10.0))
      << rig_->logs();
  std::printf(
      "[ figures  ] secure: both navigators matched the gateway %.2f s after creation; the "
      "companion's going away -> ground standby's %ld us pulse after %.0f ms\n",
      companion_match_s, pulse_for(ground_yaw), (now_s() - t0) * 1e3);
}

}  // namespace
}  // namespace pasillo
