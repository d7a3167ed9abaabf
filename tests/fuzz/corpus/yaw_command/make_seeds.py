#!/usr/bin/env python3
# Writes the seeds of fuzz_yaw_command: records of 24 bytes, little endian:
# stamp.sec i32, stamp.nanosec u32, yaw_rad f32, yaw_rate_limit_rad_s f32, method u8,
# situation u8, sequence_number u32, clock step [ms] u16 (low 10 bits used). Bit 15 of
# the step set: an rt/laser_cmd LaserCommand whose code is the method byte.
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))


def rec(sec, ns, yaw, rate, method, situation, seq, step_ms):
    return struct.pack("<iIffBBIH", sec, ns, yaw, rate, method, situation, seq, step_ms)


nan = float("nan")
inf = float("inf")
seeds = {
    "nd_flight.bin": b"".join(rec(100, i * 100000000, 0.1 * i - 0.3, 1.5, 2, i % 3, i, 100)
                              for i in range(6)),
    "axis_free.bin": rec(5, 0, 0.0, 0.0, 0, 0, 1, 100),
    "non_finite.bin": rec(1, 0, nan, 1.0, 2, 0, 1, 50) + rec(1, 0, 0.1, inf, 2, 0, 2, 50),
    "bad_codes.bin": rec(1, 0, 0.1, 1.0, 3, 0, 1, 50) + rec(1, 0, 0.1, 1.0, 2, 6, 2, 50),
    "big_yaw_deadline.bin": rec(-1, 999999999, 1e30, -5.0, 1, 4, 9, 1000) +
                            rec(2**31 - 1, 0, -3.5, 0.0, 2, 5, 10, 400),
    "laser_commands.bin": rec(0, 0, 0.0, 0.0, 1, 0, 0, 0x8000 | 20) +
                          rec(0, 0, 0.0, 0.0, 2, 0, 0, 0x8000 | 20) +
                          rec(0, 0, 0.25, 1.0, 2, 1, 1, 100) +
                          rec(0, 0, 0.0, 0.0, 9, 0, 0, 0x8000 | 20) +
                          rec(0, 0, 0.0, 0.0, 3, 0, 0, 0x8000 | 20),
}
for name, data in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)
