# cross: a crossing of two galleries; the vehicle has no goal of its own and
# must cross into any of the three branches (straight on, left or right)
# without touching a corner. Success: the centre 2 m into a branch.
family: cross
description: gallery 2.0-2.6 m wide crossing another 2.0-2.6 m wide gallery 6-10 m ahead
parameters:
  width_m: [2.0, 2.6]
  cross_w_m: [2.0, 2.6]
  leg_m: [6.0, 10.0]
  start_y_m: [-0.3, 0.3]
  start_yaw_rad: [-0.2, 0.2]
  half_m: "width_m / 2"
  far_x: "leg_m + cross_w_m"
  mid_x: "leg_m + cross_w_m / 2"
walls:
  - segment: [-5, "-half_m", "leg_m", "-half_m"]
  - segment: [-5, "half_m", "leg_m", "half_m"]
  - segment: [-5, "-half_m", -5, "half_m"]
  - segment: ["leg_m", "half_m", "leg_m", 12]
  - segment: ["leg_m", "-half_m", "leg_m", -12]
  - segment: ["far_x", "half_m", "far_x", 12]
  - segment: ["far_x", "-half_m", "far_x", -12]
  - segment: ["far_x", "half_m", "far_x + 12", "half_m"]
  - segment: ["far_x", "-half_m", "far_x + 12", "-half_m"]
  - segment: ["leg_m", 12, "far_x", 12]
  - segment: ["leg_m", -12, "far_x", -12]
  - segment: ["far_x + 12", "-half_m", "far_x + 12", "half_m"]
centre_line:
  - [[-5, 0], ["far_x + 12", 0]]
  - [["mid_x", -12], ["mid_x", 12]]
start: {x_m: 0, y_m: start_y_m, yaw_rad: start_yaw_rad}
goal:
  - ["leg_m", "half_m + 2", "far_x", "half_m + 3.5"]
  - ["leg_m", "-half_m - 3.5", "far_x", "-half_m - 2"]
  - ["far_x + 2", "-half_m", "far_x + 3.5", "half_m"]
success:
  kind: reach_goal
  time_limit_s: "(leg_m + 6) / 0.5 * 1.5 + 10"
vehicle:
  drift_sigma_m_s: 0.05
sensor:
  spurious_rate: 0.002
  error_rate: 0.002
