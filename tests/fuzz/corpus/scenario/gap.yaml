# gap: the gallery is blocked by a row of obstacles (boxes, as the cardboard
# boxes of thesis fig. 6.4) with one passable gap; the vehicle must find the
# gap and go through it without touching either side.
family: gap
description: gallery 2.8-3.4 m wide blocked at 5-7 m by boxes leaving one 1.0-1.3 m gap
parameters:
  width_m: [2.8, 3.4]
  row_x_m: [5.0, 7.0]
  row_depth_m: [0.3, 0.6]
  gap_m: [1.0, 1.3]
  gap_u: [-1.0, 1.0]           # gap centre, -1 right wall .. +1 left wall
  start_y_m: [-0.3, 0.3]
  start_yaw_rad: [-0.2, 0.2]
  half_m: "width_m / 2"
  gap_y_m: "gap_u * (half_m - gap_m / 2 - 0.25)"
  length_m: "row_x_m + row_depth_m + 5"
walls:
  - segment: [-5, "-half_m", "length_m + 5", "-half_m"]
  - segment: [-5, "half_m", "length_m + 5", "half_m"]
  - segment: [-5, "-half_m", -5, "half_m"]
obstacles:
  - box: ["row_x_m", "-half_m", "row_x_m + row_depth_m", "gap_y_m - gap_m / 2"]
  - box: ["row_x_m", "gap_y_m + gap_m / 2", "row_x_m + row_depth_m", "half_m"]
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
