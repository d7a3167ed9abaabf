# pipe: a narrow tunnel or pipe 1.2 m wide (0.25 m either side of the 0.7 m
# vehicle when centred) with two gentle bends; ND is always active (the walls
# are inside the safety radius) and the vehicle must stay centred.
family: pipe
description: tunnel 1.2 m wide, 15 m long, two bends of up to +/-1 m over 5 m (11 deg)
parameters:
  bend1_m: [-1.0, 1.0]
  bend2_m: [-1.0, 1.0]
  start_y_m: [-0.1, 0.1]
  start_yaw_rad: [-0.1, 0.1]
  y2: "bend1_m"
  y3: "bend1_m + bend2_m"
walls:
  - corridor:
      centre: [[-5, 0], [4, 0], [9, "y2"], [14, "y3"], [24, "y3"]]
      width_m: 1.2
  - segment: [-5, -0.6, -5, 0.6]
start: {x_m: 0, y_m: start_y_m, yaw_rad: start_yaw_rad}
goal:
  - [17, "y3 - 0.6", 18.5, "y3 + 0.6"]
success:
  kind: reach_goal
  time_limit_s: "18.5 / 0.5 * 1.5 + 10"
vehicle:
  drift_sigma_m_s: 0.03
sensor:
  spurious_rate: 0.002
  error_rate: 0.002
