# door: two rooms joined by a door (0.9-1.1 m free width, a standard interior
# door, 0.15 m deep frame); the vehicle starts in the first room roughly facing
# the door and must fly through it into the second room.
family: door
description: rooms 3.0-4.0 m wide, 4-6 m deep, door 0.9-1.1 m wide offset up to 0.5 m
parameters:
  room_a_w_m: [3.0, 4.0]
  room_b_w_m: [3.0, 4.0]
  room_a_l_m: [4.0, 6.0]
  room_b_l_m: [4.0, 6.0]
  door_m: [0.9, 1.1]
  door_y_m: [-0.5, 0.5]
  start_y_m: [-0.3, 0.3]
  start_yaw_rad: [-0.15, 0.15]
  a_half: "room_a_w_m / 2"
  b_half: "room_b_w_m / 2"
  wall_x: "room_a_l_m - 1"        # door wall, the start is at x = 0
  b_x: "wall_x + 0.15"
  b_end: "b_x + room_b_l_m"
walls:
  - box: [-1.1, "-a_half", -1, "a_half"]                       # room A back wall
  - segment: [-1, "-a_half", "wall_x", "-a_half"]
  - segment: [-1, "a_half", "wall_x", "a_half"]
  - box: ["wall_x", "-max(a_half, b_half)", "b_x", "door_y_m - door_m / 2"]
  - box: ["wall_x", "door_y_m + door_m / 2", "b_x", "max(a_half, b_half)"]
  - segment: ["b_x", "-b_half", "b_end", "-b_half"]
  - segment: ["b_x", "b_half", "b_end", "b_half"]
  - box: ["b_end", "-b_half", "b_end + 0.1", "b_half"]         # room B far wall
start: {x_m: 0, y_m: start_y_m, yaw_rad: start_yaw_rad}
goal:
  - ["b_x + 1.0", "-b_half", "b_x + 2.0", "b_half"]
success:
  kind: reach_goal
  time_limit_s: "(b_x + 2) / 0.5 * 1.5 + 10"
vehicle:
  drift_sigma_m_s: 0.05
sensor:
  spurious_rate: 0.002
  error_rate: 0.002
