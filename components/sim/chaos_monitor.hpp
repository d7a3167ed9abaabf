// The referee of a chaos flight, fed with what the firmware really receives
// (the set-points decoded from the link bytes after the fault injection) and
// the pulse it drives: when fresh navigator commands stop, how long until the
// pulse is neutral; whether the pulse ever follows a command that is not the
// newest (a replayed, duplicated or out-of-order one) or one older than the
// bound (stale); and, per injected fault, the time until the chain steers again.
#ifndef PASILLO_COMPONENTS_SIM_CHAOS_MONITOR_HPP
#define PASILLO_COMPONENTS_SIM_CHAOS_MONITOR_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace pasillo {
namespace simproc {

/// The promises checked.
struct ChaosMonitorConfig {
  double neutral_bound_s = 0.3;  ///< [s] last fresh command -> neutral pulse, at most
  double steering_gap_s = 0.3;   ///< [s] a fresh command at least this often: steering
  double grace_s = 1.0;          ///< [s] an outage starting this long after a fault's end is its
  uint16_t neutral_us = 1500;    ///< [us] the neutral pulse
  /// [s] a gap between ticks this long: the simulator (and its firmware) was not scheduled;
  /// an outage measured across one is reported apart, not judged
  double stall_s = 0.05;
};

/// One injected fault and what it did to the steering.
struct FaultOutcome {
  uint32_t id = 0;
  std::string kind;
  double start_s = 0.0;    ///< [s] injected (monitor clock)
  double end_s = 0.0;      ///< [s] lifted (= start for a kill or a restart)
  bool outage = false;     ///< the chain stopped steering because of it
  bool recovered = false;  ///< steering again after the outage
  /// [s] fault lifted -> the first fresh command after the outage; -1 when the flight ended
  /// during the outage before the fault's end + grace (not judged)
  double recovery_s = 0.0;
};

/// What the monitor found.
struct ChaosFindings {
  /// [s] one per outage whose last command steered (a non-neutral pulse): that command's
  /// arrival -> the neutral pulse
  std::vector<double> neutral_latency_s;
  uint32_t already_neutral = 0;  ///< outages whose last command asked for no yaw
  /// [s] latencies measured across a stall of the simulator (an overloaded host): not judged
  std::vector<double> stalled_latency_s;
  uint32_t stalls = 0;          ///< gaps of stall_s or more between ticks
  uint32_t late_neutral = 0;    ///< outages whose latency exceeded the bound
  uint32_t foreign_pulses = 0;  ///< pulse changes to a value that is not the newest command's
  uint32_t fresh_commands = 0;  ///< fresh navigator set-points seen by the firmware
  uint32_t old_commands = 0;    ///< navigator set-points older than the newest seen (replays)
  uint32_t stale_commands = 0;  ///< navigator set-points older than neutral_bound_s on arrival
  std::vector<double> command_age_s;  ///< [s] age of every fresh command on arrival
  std::vector<double> stale_age_s;    ///< [s] age of every stale command on arrival
  uint32_t outages = 0;               ///< times fresh commands stopped for steering_gap_s
  std::vector<FaultOutcome> faults;
};

/// Feed on_setpoint() for every set-point the firmware receives, then tick() after every
/// firmware step; times on one monotonic clock [s].
class ChaosMonitor {
 public:
  explicit ChaosMonitor(const ChaosMonitorConfig& config);

  /// A valid set-point reached the firmware at t_s: its command stamp [ms] (low 32 bits),
  /// whether it is a navigator's (false: the gateway's neutral), the pulse it asks [us] and
  /// its age [s] (now - stamp on the wall clock: the scan's age). A navigator set-point
  /// older than neutral_bound_s is stale: like an older stamp, it must not move the pulse.
  void on_setpoint(double t_s, uint32_t stamp_ms, bool navigator, uint16_t pulse_us,
                   double age_s = 0.0);
  /// The firmware drives pulse_us [us] at t_s [s].
  void tick(double t_s, uint16_t pulse_us);
  /// A fault was injected at t_s, lifted at t_s + duration_s [s].
  void on_fault(uint32_t id, const std::string& kind, double t_s, double duration_s);
  /// True while fresh commands come (the last one within steering_gap_s).
  bool steering() const { return steering_; }
  /// Ends the run at t_s [s] (an outage still open counts as not recovered).
  void finish(double t_s);
  const ChaosFindings& findings() const { return findings_; }

 private:
  enum class FaultState { kWatching, kInOutage, kDone };
  struct Watch {
    FaultState state = FaultState::kWatching;
  };

  void outage_begins(double t_s);
  void outage_ends(double t_s);

  ChaosMonitorConfig config_;
  ChaosFindings findings_;
  std::vector<Watch> watch_;
  bool any_fresh_ = false;
  uint32_t last_stamp_ms_ = 0;
  double last_fresh_s_ = 0.0;
  uint16_t expected_pulse_us_;
  uint16_t last_fresh_pulse_us_;
  uint16_t last_pulse_us_;
  double neutral_since_s_ = 0.0;
  bool steering_ = false;
  bool latency_pending_ = false;
  bool ticked_ = false;
  double last_tick_s_ = 0.0;
  bool stalled_ = false;  // a stall since the last fresh command

  void record_latency(double latency_s);
};

}  // namespace simproc
}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_SIM_CHAOS_MONITOR_HPP
