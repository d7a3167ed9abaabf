# handback: two_obstacles' worlds, but the vehicle starts where a pilot may hand
# back after a failsafe: 1-2.5 m before the column, off the axis by up to 0.8 m,
# at any heading within 1.2 rad, at cruise speed (harsher than the pilot's
# acceleration from rest). Chaos finding 7 (docs/RELIABILITY.md):
#   pasillo sim batch --scenario tests/sim/scenarios/handback.yaml --runs 2000
family: handback
description: two_obstacles' gallery, started beside the obstacles at odd headings
parameters:
  width_m: [2.4, 3.0]
  first_x_m: [4.0, 6.0]
  spacing_m: [3.0, 5.0]
  box_m: [0.4, 0.6]
  column_r_m: [0.15, 0.3]
  side: {choice: [-1, 1]}       # side of the first obstacle (+1 left)
  first_c_m: [0.0, 0.45]        # centre offset of each obstacle from the centre line
  second_c_m: [0.0, 0.45]
  start_y_m: [-0.8, 0.8]
  start_x_m: ["first_x_m + spacing_m - 2.5", "first_x_m + spacing_m - 1.0"]
  start_yaw_rad: [-1.2, 1.2]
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
start: {x_m: start_x_m, y_m: start_y_m, yaw_rad: start_yaw_rad}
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
