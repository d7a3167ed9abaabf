# pasillo-laser: the URG-04LX driver. Every key is optional; unknown keys are rejected.
# `session:` is core::scip::SessionConfig, the same keys as the firmware's `laser:`
# section (docs/PARAMETERS.md lists ranges and defaults).
session:
  start_step: 44              # [step] first step of MS/MD (URG-04LX: AMIN 44)
  end_step: 725               # [step] last step (AMAX 725)
  cluster: 0                  # steps merged per reading, 0 = 1
  three_char: false           # MD (3-character, to 5.6 m) instead of MS (to 4.095 m)
  baud: 115200                # [bit/s] operating rate: probed first, set with SS after detection
  power_on_baud: 19200        # [bit/s] the sensor's rate after power-on, probed second (0 = none)
  probe_all_rates: true       # then every other URG rate
  reply_timeout_ms: 400       # [ms] wait for a command reply
  attempts: 3                 # sends of a command (probing: rounds over the rates)
  scan_timeout_ms: 1000       # [ms] no scan this long while sending: session lost
  max_consecutive_errors: 5   # [frames] rejected frames in a row while sending: session lost
  autostart: false            # the owner sends init and start at boot
frame_id: laser               # LaserScan.header.frame_id
mount:                        # where the laser sits on the vehicle: rt/tf_static parent -> frame_id
  parent_frame_id: base_link  # the vehicle's frame (REP-105)
  x_m: 0.0                    # [m] laser origin forward of base_link's
  y_m: 0.0                    # [m] left
  z_m: 0.0                    # [m] up
  roll_rad: 0.0               # [rad] about x
  pitch_rad: 0.0              # [rad] about y (after the roll)
  yaw_rad: 0.0                # [rad] about z (after roll and pitch): where the scan's x points
diagnostics:                  # rt/diagnostics thresholds (docs/DIAGNOSTICS.md)
  rate_tolerance: 0.1         # scan rate error allowed beyond the expected range (line and motor)
  window_s: 5                 # [s] window of the scan rate and the bad frames
  bad_frames_warn: 1          # [frames] rejected frames in the window that warn, 0 = off
