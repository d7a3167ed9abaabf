# A short straight gallery (6 m, 2.4 m wide, no obstacles) for the secure
# flight test (tests/security/test_secure_flight.cpp): flown in about 15 s.
family: secure_gallery
description: straight gallery 2.4 m wide, 6 m long, no obstacles
walls:
  - segment: [-5, -1.2, 11, -1.2]
  - segment: [-5, 1.2, 11, 1.2]
  - segment: [-5, -1.2, -5, 1.2]
centre_line: [[-5, 0], [11, 0]]
start: {x_m: 0, y_m: 0.2, yaw_rad: 0.15}
goal:
  - [4.5, -1.2, 6, 1.2]
success:
  kind: reach_goal
  time_limit_s: 40
