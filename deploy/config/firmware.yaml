# pasillo-firmware-host / F28335 firmware. Every key is optional; unknown keys are rejected.
mode: companion                 # companion (yaw set-points from the link) | standalone (laser + ND on-chip)
companion_start_sending: true   # companion: boot in state sending (false: stopped until a LaserCommand start)
pwm:
  sysclkout_hz: 150000000       # [Hz] F28335 SYSCLKOUT
  frequency_hz: 73              # [Hz] yaw pulse frame rate (13.7 ms, thesis 5.3.3)
  pulse_min_us: 1000            # [us] clamp low (>= 1000)
  pulse_max_us: 2000            # [us] clamp high (<= 2000)
  neutral_us: 1500              # [us] no yaw; also the failsafe pulse
  gain_us_per_rad: 500          # [us/rad] CCW-positive (left) yaw -> longer pulse; negative if the channel is reversed
  dead_band_rad: 0.01           # [rad] |yaw| at or below -> neutral
failsafe:
  timeout_ms: 300               # [ms] no valid set-point for this long -> neutral pulse
link:
  api_mode: 2                   # XBee AP: 2 escaped, 1 unescaped
  ground_address64: 0x000000000000FFFF  # destination of every frame sent (broadcast)
  frame_timeout_ms: 100         # [ms] inter-byte timeout of a partial frame
  telemetry_period_ms: 200      # [ms] FirmwareTelemetry period (5 Hz)
signing:                        # link signing (docs/LINK.md "Signing"); off: the demo and tests run unsigned
  enabled: false                # true: sign every message sent; act only on the other end's authentic, fresh ones
  # key_file: link.key          # 64 hex digits (head -c 32 /dev/urandom | xxd -p -c 64), chmod 600; relative to this file (--link-key wins)
  link_id: 1                    # link id this end signs with (gateway 0, firmware 1)
  peer_link_id: 0               # the other end's link id, the only one accepted
laser:                          # standalone mode only: core::scip::SessionConfig, as laser.yaml's session:
  start_step: 44                # [step] first step of MS/MD (URG-04LX: AMIN 44)
  end_step: 725                 # [step] last step (AMAX 725)
  cluster: 0                    # steps merged per reading, 0 = 1
  three_char: false             # MD (3-character, to 5.6 m) instead of MS (to 4.095 m)
  baud: 115200                  # [bit/s] operating rate: probed first, set with SS after detection
  power_on_baud: 19200          # [bit/s] the sensor's rate after power-on, probed second (0 = none)
  probe_all_rates: true         # then every other URG rate
  reply_timeout_ms: 400         # [ms] wait for a command reply
  attempts: 3                   # sends of a command (probing: rounds over the rates)
  scan_timeout_ms: 1000         # [ms] no scan this long while sending: session lost (uninitialised)
  max_consecutive_errors: 5     # [frames] rejected frames in a row while sending: session lost
  autostart: false              # init + start at boot without a ground command
median:
  half_window: 2                # K of the 2K+1 median window (thesis 5.3.1.1)
nav:                            # standalone mode only: the keys and values of navigator.yaml (a test keeps them equal)
  method: nd              # axis | potential | nd
  safety_radius_m: 2.5    # [m] R, (0, 20]
  axis:
    min_range_m: 0.02     # [m]
    max_range_m: 10.0     # [m]
    density_weighting: true
    origin: sensor        # sensor | centroid
    min_points: 10        # [points] >= 2
  potential:
    amplitude: 1.0        # A [-], (0, 1000]
    sigma_x_m: 0.4        # [m] [0.01, 5]
    sigma_y_m: 0.4        # [m] [0.01, 5]
    cutoff_sigmas: 4.0    # [sigma] [2, 10]
    normalisation: arc_length  # none | arc_length
    max_range_m: 4.0      # [m]
    goal_distance_m: 2.0  # [m]
    attractive_gain: 1.0  # [1/m]
    conic_radius_m: 0.5   # [m]
    min_gradient: 0.05    # [1/m]
    descent_steps: 12     # [steps] 0..64
    descent_step_m: 0.2   # [m]
    goal_tolerance_m: 0.3 # [m]
  nd:
    vehicle_diameter_m: 0.7      # [m] (0, 5]
    margin_m: 0.1                # [m] [0, 2]
    width_gain_rad_per_m: 3.0    # [rad/m]
    width_cap_m: 0.5             # [m]
    hysteresis_margin_rad: 0.15  # [rad]
    hysteresis_match_rad: 0.3    # [rad]
    security_distance_m: 0.8     # [m] Ds: nearer points push the direction away (0 = off)
    axis_lookahead_m: 0.6        # [m] narrow gap: pursue its centre line this far ahead (0 = off)
  drift:
    enabled: true          # estimate the sideways drift from the scans, steer the track
    gain: 1.0              # [-] share of the sideslip turned into crab
    filter_tau_s: 0.3      # [s] low-pass of the velocity estimate
    max_crab_rad: 0.35     # [rad] largest crab angle
    min_speed_m_s: 0.2     # [m/s] slower: the crab fades out
    max_range_m: 4.0       # [m] farthest reading registered
    max_velocity_m_s: 3.0  # [m/s] faster registrations are rejected
  yaw:
    max_yaw_rad: 1.0      # [rad] (0, pi]
    max_rate_rad_s: 3.0   # [rad/s] 0 = unlimited
