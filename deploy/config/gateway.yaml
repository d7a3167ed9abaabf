# pasillo-gateway: the DDS <-> serial/XBee link to the F28335 firmware. Every key is
# optional and unknown keys are rejected; options on the command line win. Values here
# are the defaults. See docs/GATEWAY.md.
transport: xbee               # xbee (local XBee radio, API frames with Transmit Status) | uart
serial:
  baud: 115200                # [bit/s] 19200, 38400, 57600, 115200, 230400, 250000, 500000, 750000
xbee:
  api_mode: 2                 # AP of the radio: 1 (no escaping) or 2 (escaped)
  destination64: 0x0013A20040000002  # 64-bit address of the firmware's radio (0xFFFF: broadcast)
  max_retries: 2              # re-sends after a failed or missing Transmit Status, 0..10
  status_timeout_ms: 200      # [ms] wait for a Transmit Status, 10..5000
timing:
  setpoint_period_ms: 100     # [ms] re-send of the last set-point, 10..100 (at least 10 Hz)
  heartbeat_period_ms: 200    # [ms] heartbeat period (the firmware echoes each: round-trip time)
  deadline_ms: 300            # [ms] no valid rt/yaw_cmd for this long: neutral set-point + alarm
  max_command_age_ms: 300     # [ms] a command from a scan older than this at the firmware (age + RTT/2) is sent as neutral (0: off)
  status_period_ms: 200       # [ms] rt/link_status period
  frame_timeout_ms: 100       # [ms] a partial frame older than this is dropped
reconnect:
  backoff_min_ms: 200         # [ms] first delay before re-opening a lost device
  backoff_max_ms: 5000        # [ms] longest delay (doubles each failed attempt)
signing:                      # link signing (docs/LINK.md "Signing"); off: the demo and tests run unsigned
  enabled: false              # true: sign every message sent; act only on the other end's authentic, fresh ones
  # key_file: link.key        # per-vehicle key: 64 hex digits, chmod 600, relative to this file (--link-key wins)
  link_id: 0                  # link id this end signs with (gateway 0, firmware 1)
  peer_link_id: 1             # the other end's link id, the only one accepted
  # state_file: /var/lib/pasillo/link-signing.state  # timestamps reserved ahead across restarts (--signing-state)
diagnostics:                  # rt/diagnostics thresholds (docs/DIAGNOSTICS.md)
  rtt_warn_ms: 150            # [ms] mean heartbeat round trip in the window: WARN
  rtt_error_ms: 300           # [ms] mean heartbeat round trip in the window: ERROR
  loss_warn: 0.05             # link loss in the window (worst of heartbeats unanswered, XBee attempts failed, telemetry gaps): WARN
  loss_error: 0.25            # link loss in the window: ERROR
  window_s: 10                # [s] window of the loss and the round trip
