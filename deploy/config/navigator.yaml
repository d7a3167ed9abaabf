# pasillo navigator settings (core::NavigatorConfig); every key is optional and
# unknown keys are rejected. Values here are the core defaults (safety_radius_m
# 2.5 m: measured in closed loop, docs/SIMULATION.md); firmware.yaml's nav: section
# holds the same keys and values. Ranges and docs: docs/PARAMETERS.md.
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
diagnostics:            # rt/diagnostics thresholds (docs/DIAGNOSTICS.md); the host's only (not in firmware.yaml's nav:)
  min_rate_hz: 7        # [Hz] input scan rate: lowest that is OK (before the tolerance)
  max_rate_hz: 11       # [Hz] highest that is OK
  rate_tolerance: 0.1   # rate error allowed beyond [min, max]
  window_s: 5           # [s] window of the rate and the lost scans
  lost_warn: 0.05       # lost / received scans in the window: WARN
  lost_error: 0.3       # lost / received scans in the window: ERROR
  compute_p99_warn_us: 20000    # [us] p99 navigator compute time per scan: WARN
  compute_p99_error_us: 100000  # [us] p99 navigator compute time per scan: ERROR
