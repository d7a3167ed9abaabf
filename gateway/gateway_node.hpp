// GatewayNode: the pasillo-gateway process' node. DDS side: rt/yaw_cmd in
// (EXCLUSIVE ownership, deadline; the owner's source and strength tracked),
// rt/laser_cmd in, rt/firmware_telemetry, rt/nav_telemetry (the firmware's
// NavSummary, source "firmware") and rt/link_status out. A link thread owns
// the serial device and a LinkSession, and re-opens the device with back-off
// after a loss.
#ifndef PASILLO_GATEWAY_GATEWAY_NODE_HPP
#define PASILLO_GATEWAY_GATEWAY_NODE_HPP

#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "components/common/dds/node.hpp"
#include "components/common/params/param_server.hpp"
#include "components/common/serial/serial_port.hpp"
#include "gateway/command_order.hpp"
#include "gateway/gateway_config.hpp"
#include "gateway/gateway_diagnostics.hpp"
#include "gateway/link_session.hpp"
#include "gateway/signing_state_file.hpp"
#include "pasillo/msg/FirmwareTelemetryPubSubTypes.h"
#include "pasillo/msg/LaserCommandPubSubTypes.h"
#include "pasillo/msg/LinkStatusPubSubTypes.h"
#include "pasillo/msg/NavTelemetryPubSubTypes.h"
#include "pasillo/msg/YawCommandPubSubTypes.h"

namespace pasillo {
namespace gateway {

/// Ownership strengths of the rt/yaw_cmd writers, from discovery (participant listener).
class YawWriterStrengths : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// Fast DDS callback: remembers (or forgets) each rt/yaw_cmd writer's strength.
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  /// Fast DDS callback: a participant listener with every status takes DATA_ON_READERS
  /// before the readers see DATA_AVAILABLE; hand the data on to the readers' listeners.
  void on_data_on_readers(eprosima::fastdds::dds::Subscriber* subscriber) override;
  /// The strength of the writer behind a sample's publication handle; -1 when unknown.
  int32_t strength_of(const eprosima::fastrtps::rtps::InstanceHandle_t& publication) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, int32_t> strengths_;
};

class GatewayNode {
 public:
  /// Creates the DDS entities and starts the link thread; throws dds::DdsError.
  /// config_file: what `pasillo param set --save` rewrites ("" = none).
  GatewayNode(const GatewayConfig& config, const dds::NodeOptions& options,
              std::shared_ptr<spdlog::logger> logger, const std::string& config_file = "");
  /// Sends a last neutral set-point, stops the link thread, then the DDS entities.
  ~GatewayNode();
  GatewayNode(const GatewayNode&) = delete;
  GatewayNode& operator=(const GatewayNode&) = delete;

 private:
  struct YawMail {
    bool fresh = false;
    core::link::YawSetpoint setpoint{};
    std::string source;
    int32_t strength = -1;
  };

  void make_entities();
  void on_yaw_command(const pasillo::msg::YawCommand& msg,
                      const eprosima::fastdds::dds::SampleInfo& info);
  void on_laser_command(const pasillo::msg::LaserCommand& msg);
  /// A command whose scan will be older than timing.max_command_age_ms when it reaches the
  /// firmware (its age now plus half the last measured round trip) becomes the neutral
  /// set-point (it still shows a live navigator: the deadline is not its business). Link
  /// thread: at transmission, with the session's round trip.
  void neutralise_if_stale(const std::string& source, core::link::YawSetpoint* setpoint);
  void wake();
  void run();
  void drain_mail(uint32_t now_ms);
  bool write_line(const uint8_t* data, size_t n);
  void try_open(uint32_t now_ms);
  void lose_line(const std::string& error, uint32_t now_ms);
  void log_rejections();
  void publish_status(uint32_t now_ms);
  void keep_signing_state();
  void start_param_server(const std::string& config_file);
  void apply_config(const GatewayConfig& next);  // DDS thread: hands it to run()
  void take_pending_config();                    // link thread: the clean point
  uint32_t now_ms() const;

  GatewayConfig config_;
  std::shared_ptr<spdlog::logger> log_;
  std::chrono::steady_clock::time_point start_;
  YawWriterStrengths strengths_;

  std::mutex mutex_;
  YawMail yaw_mail_;
  std::deque<core::link::LaserAction> laser_mail_;
  std::atomic<uint32_t> commands_received_{0};
  std::atomic<uint32_t> commands_rejected_{0};
  std::atomic<uint32_t> commands_stale_{0};
  CommandOrder order_;  // under mutex_
  std::atomic<uint32_t> laser_rejected_{0};
  std::atomic<bool> stop_{false};
  int wake_fd_ = -1;
  std::optional<GatewayConfig> pending_config_;  // under mutex_: a live change for run()
  std::condition_variable config_cv_;            // run() took pending_config_

  // Link thread only.
  serial::SerialPort port_;
  std::unique_ptr<LinkSession> session_;
  bool line_failed_ = false;
  std::string line_error_;
  bool opened_once_ = false;
  uint32_t reconnects_ = 0;
  uint32_t next_open_ms_ = 0;
  uint32_t backoff_ms_ = 0;
  uint32_t open_failures_ = 0;
  uint32_t logged_frame_rejects_ = 0;
  uint32_t logged_message_rejects_ = 0;
  std::unique_ptr<SigningStateFile> signing_state_;
  bool signing_state_failed_ = false;
  std::string owner_source_;
  int32_t owner_strength_ = -1;
  uint32_t nav_sequence_ = 0;
  pasillo::msg::FirmwareTelemetry telemetry_msg_;
  pasillo::msg::NavTelemetry nav_msg_;
  core::link::NavObstacles obstacles_{};  // the last NavObstacles, until its NavSummary
  bool have_obstacles_ = false;
  pasillo::msg::LinkStatus status_msg_;

  std::unique_ptr<dds::Node> node_;
  dds::Reader<pasillo::msg::YawCommandPubSubType>* yaw_reader_ = nullptr;
  dds::Reader<pasillo::msg::LaserCommandPubSubType>* laser_reader_ = nullptr;
  dds::Writer<pasillo::msg::FirmwareTelemetryPubSubType>* telemetry_writer_ = nullptr;
  dds::Writer<pasillo::msg::NavTelemetryPubSubType>* nav_writer_ = nullptr;
  dds::Writer<pasillo::msg::LinkStatusPubSubType>* status_writer_ = nullptr;
  std::unique_ptr<GatewayDiagnostics> diagnostics_;  // rt/diagnostics (before node_ goes)
  std::thread thread_;
  std::unique_ptr<params::ParamServer> params_;  // deleted after node_ (its reader calls it)
};

}  // namespace gateway
}  // namespace pasillo

#endif  // PASILLO_GATEWAY_GATEWAY_NODE_HPP
