# pasillo-filter: median filter of window 2K+1 over neighbouring readings.
median:
  half_window: 2  # K [readings], 0..15; 0 copies the scan
diagnostics:                  # rt/diagnostics thresholds (docs/DIAGNOSTICS.md)
  min_rate_hz: 7              # [Hz] input scan rate: lowest that is OK (before the tolerance)
  max_rate_hz: 11             # [Hz] highest that is OK
  rate_tolerance: 0.1         # rate error allowed beyond [min, max]
  window_s: 5                 # [s] window of the rate and the lost scans
  lost_warn: 0.05             # lost / received scans in the window: WARN
  lost_error: 0.3             # lost / received scans in the window: ERROR
  compute_p99_warn_us: 20000  # [us] p99 filter time per scan: WARN
  compute_p99_error_us: 100000  # [us] p99 filter time per scan: ERROR
