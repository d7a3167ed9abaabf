# dead_end: a gallery closed by an end wall. The navigator (ND) must report
# blocked and command no turn into a wall; the run ends at the first blocked
# report (the pilot, who holds pitch, would stop there). Success: kBlocked
# reported with |yaw set-point| <= 0.05 rad while the centre is within 2.5 m of
# the end wall, and no collision before.
family: dead_end
description: gallery 2.0-3.0 m wide ending in a wall 8-14 m ahead
parameters:
  width_m: [2.0, 3.0]
  length_m: [8.0, 14.0]
  start_y_m: [-0.3, 0.3]
  start_yaw_rad: [-0.2, 0.2]
  half_m: "width_m / 2"
walls:
  - segment: [-5, "-half_m", "length_m", "-half_m"]
  - segment: [-5, "half_m", "length_m", "half_m"]
  - segment: [-5, "-half_m", -5, "half_m"]
  - box: ["length_m", "-half_m - 0.1", "length_m + 0.1", "half_m + 0.1"]
centre_line: [[-5, 0], ["length_m", 0]]
start: {x_m: 0, y_m: start_y_m, yaw_rad: start_yaw_rad}
success:
  kind: blocked
  time_limit_s: "length_m / 0.5 * 1.5 + 10"
  blocked_region:
    - ["length_m - 2.5", "-half_m", "length_m", "half_m"]
  blocked_max_yaw_rad: 0.05
vehicle:
  drift_sigma_m_s: 0.05
sensor:
  spurious_rate: 0.002
  error_rate: 0.002
