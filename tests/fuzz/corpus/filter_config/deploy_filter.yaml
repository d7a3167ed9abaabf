# pasillo-filter: median filter of window 2K+1 over neighbouring readings.
median:
  half_window: 2  # K [readings], 0..15; 0 copies the scan
