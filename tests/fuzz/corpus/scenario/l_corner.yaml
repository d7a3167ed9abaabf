# l_corner: a gallery that turns 90 degrees (left or right); the vehicle must
# follow it round the corner into the new leg.
family: l_corner
description: gallery 2.0-3.0 m wide, 6-10 m to a 90 deg corner, either side
parameters:
  width_m: [2.0, 3.0]
  leg_m: [6.0, 10.0]
  side: {choice: [-1, 1]}       # +1 turns left
  start_y_m: [-0.3, 0.3]
  start_yaw_rad: [-0.2, 0.2]
  half_m: "width_m / 2"
walls:
  - corridor:
      centre: [[-5, 0], ["leg_m", 0], ["leg_m", "side * 12"]]
      width_m: width_m
  - segment: [-5, "-half_m", -5, "half_m"]
  - segment: ["leg_m - half_m", "side * 12", "leg_m + half_m", "side * 12"]
start: {x_m: 0, y_m: start_y_m, yaw_rad: start_yaw_rad}
goal:
  - ["leg_m - half_m", "side * 4.5 - 0.75", "leg_m + half_m", "side * 4.5 + 0.75"]
success:
  kind: reach_goal
  time_limit_s: "(leg_m + 4.5) / 0.5 * 1.5 + 10"
vehicle:
  drift_sigma_m_s: 0.05
sensor:
  spurious_rate: 0.002
  error_rate: 0.002
