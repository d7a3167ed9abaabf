# pasillo-viewer: the ground station (pasillo-viewer --config FILE). Every key is
# optional and unknown keys are rejected; options on the command line win. Values here
# are the defaults. See docs/VIEWER.md and docs/PARAMETERS.md ("viewer").
window: true                  # open a window when $DISPLAY is set (--headless: false)
world: auto                   # when the world panel is drawn: auto (once rt/sim_state or rt/sim_world arrives) | on | off
# snapshot: viewer.png        # PNG written at exit, after snapshot_after frames, on 'p' and on SIGUSR1; relative to this file
snapshot_after: 0             # [frames] also write the snapshot after this many frames, 0 = only at exit
# video: viewer.avi           # MJPG video (.avi) of every frame drawn; relative to this file
video_fps: 10                 # [Hz] playback rate of the video, [0.5, 120]
max_frames: 0                 # [frames] stop after this many frames, 0 = no limit
duration_s: 0                 # [s] stop after this long, 0 = no limit
max_fps: 30                   # [Hz] frames drawn per second at most, [1, 240]
min_fps: 4                    # [Hz] frames drawn per second at least (status refresh), <= max_fps
navigator_config: navigator.yaml  # the navigators' YAML (radii, field evaluated when no grid is sent); relative to this file
render:                       # layout and layers of a frame
  view_px: 720                # [px] side of the square robot view, 120..4096
  view_radius_m: 4.5          # [m] half the side of the robot view (the scale), [0.5, 50]
  panel_px: 360               # [px] width of the status panel, 200..2000
  world_px: 480               # [px] width of the world panel (when drawn), 120..4096
  arrow_every_cells: 6        # [cells] spacing of the potential's descent arrows, 1..100
  yaw_arrow_m: 1.6            # [m] length of the yaw set-point arrow
  heat_map: true              # layers: heat map of the potential
  contours: true              # iso-potential lines over the heat map
  rings: true                 # range rings every metre
  gradient: true              # descent arrows of the potential
  scan: true                  # scan points
  safety_radius: true         # safety radius circle
  axis: true                  # principal axis
  gaps: true                  # ND gaps and the chosen point
  yaw_arrow: true             # yaw set-point arrow
  footprint: true             # vehicle footprint (the navigator's nd.vehicle_diameter_m)
  obstacles: true             # obstacles a navigator reported (the firmware's, in standalone mode)
