#!/usr/bin/env python3
# Writes the seeds of fuzz_topic_json: one type byte (index into the target's list:
# 0 LaserScan, 1 YawCommand, 2 NavTelemetry, 3 NavigatorSelect, 4 LaserCommand, ...)
# followed by the JSON a user gives `pasillo topic pub` (docs/CLI_LIVE.md examples).
import os

here = os.path.dirname(os.path.abspath(__file__))
seeds = {
    "scan_doc.bin": (0, '{"angle_min":-0.5,"angle_increment":0.5,"angle_max":0.5,'
                        '"range_max":5.6,"ranges":[1.0,"inf",2.0]}'),
    "scan_header.bin": (0, '{"header":{"stamp":{"sec":12,"nanosec":500000000},'
                           '"frame_id":"laser"},"ranges":[null,"nan","-inf",0.02]}'),
    "yaw_cmd.bin": (1, '{"stamp":{"sec":1,"nanosec":2},"yaw_rad":0.25,'
                       '"yaw_rate_limit_rad_s":1.5,"method":2,"situation":1,'
                       '"source":"nav_a","sequence_number":7}'),
    "nav_telemetry.bin": (2, '{"source":"nav_a","gaps":[],"chosen_gap":-1,'
                             '"chosen_point":{"x":1.0,"y":-0.5},"obstacles":[{"x":0.5,"y":0.1}]}'),
    "nav_select.bin": (3, '{"target":"","method":1,"active":true,"strength":-1}'),
    "laser_cmd_doc.bin": (4, '{"command":2}'),
    "laser_state.bin": (5, '{}'),
    "sim_world.bin": (9, '{"walls":[{"a":{"x":0,"y":1},"b":{"x":5,"y":1}}],"goal":[]}'),
}
for name, (kind, text) in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(bytes([kind]) + text.encode())
