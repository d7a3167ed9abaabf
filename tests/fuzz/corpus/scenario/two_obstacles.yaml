# two_obstacles: a gallery with two obstacles on alternate sides (thesis fig.
# 6.5): a box, then a column; the vehicle must avoid both and carry on.
family: two_obstacles
description: gallery 2.4-3.0 m wide, a 0.4-0.6 m box then a 0.15-0.3 m radius column 3-5 m later
parameters:
  width_m: [2.4, 3.0]
  first_x_m: [4.0, 6.0]
  spacing_m: [3.0, 5.0]
  box_m: [0.4, 0.6]
  column_r_m: [0.15, 0.3]
  side: {choice: [-1, 1]}       # side of the first obstacle (+1 left)
  first_c_m: [0.0, 0.45]        # centre offset of each obstacle from the centre line
  second_c_m: [0.0, 0.45]
  start_y_m: [-0.3, 0.3]
  start_yaw_rad: [-0.2, 0.2]
  half_m: "width_m / 2"
  second_x_m: "first_x_m + spacing_m"
  length_m: "second_x_m + 5"
walls:
  - segment: [-5, "-half_m", "length_m + 5", "-half_m"]
  - segment: [-5, "half_m", "length_m + 5", "half_m"]
  - segment: [-5, "-half_m", -5, "half_m"]
obstacles:
  - box: ["first_x_m - box_m / 2", "side * first_c_m - box_m / 2",
          "first_x_m + box_m / 2", "side * first_c_m + box_m / 2"]
  - circle: ["second_x_m", "-side * second_c_m", "column_r_m"]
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
