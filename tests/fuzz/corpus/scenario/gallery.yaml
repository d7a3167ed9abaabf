# gallery: a straight gallery with no obstacles (thesis fig. 6.3); the vehicle
# must fly centred to the far end. Start off-centre and skewed.
family: gallery
description: straight gallery 2.0-3.0 m wide, 14-20 m long, no obstacles
parameters:
  width_m: [2.0, 3.0]
  length_m: [14.0, 20.0]
  start_y_m: [-0.35, 0.35]
  start_yaw_rad: [-0.3, 0.3]
  half_m: "width_m / 2"
walls:
  - segment: [-5, "-half_m", "length_m + 5", "-half_m"]
  - segment: [-5, "half_m", "length_m + 5", "half_m"]
  - segment: [-5, "-half_m", -5, "half_m"]
centre_line: [[-5, 0], ["length_m + 5", 0]]
start: {x_m: 0, y_m: start_y_m, yaw_rad: start_yaw_rad}
goal:
  - ["length_m - 1.5", "-half_m", "length_m", "half_m"]
success:
  kind: reach_goal
  time_limit_s: "length_m / 0.5 * 1.5 + 10"
vehicle:
  drift_sigma_m_s: 0.05
sensor:
  spurious_rate: 0.002
  error_rate: 0.002
