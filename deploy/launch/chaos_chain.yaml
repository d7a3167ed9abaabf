# The chain of a chaos flight (`pasillo chaos`, docs/RELIABILITY.md): what runs
# on the companion board and the ground PC around a pasillo-sim that the harness
# starts itself (the world outlives a restart of this supervisor): the laser
# driver on the sim's URG pty, the filter, the active ND navigator (strength
# 100) and a standby one (strength 50), the gateway on the sim's link pty and an
# optional headless viewer. Every process is restarted whenever it exits (as
# systemd's Restart=always), so a SIGTERM is a restart.
#   pasillo launch deploy/launch/chaos_chain.yaml --arg urg=PTY --arg link=PTY
# `pasillo chaos --signed` also gives link_key=FILE and signing_state=FILE: the
# gateway signs the link (the simulator's firmware has the same key).
args:
  urg: /dev/null                        # the sim's URG-04LX pty link
  link: /dev/null                       # the sim's firmware link pty
  link_key: ""                          # the link key file; "": an unsigned link
  signing_state: ""                     # the gateway's signing state file ("": none)
  viewer_program: pasillo-viewer        # "true" (and viewer_restart never): no viewer
  viewer_restart: always
  config_dir: ${launch_dir}/../config
processes:
  - name: laser
    cmd: [pasillo-laser, --port, "${urg}", --config, "${config_dir}/laser.yaml"]
    restart: always
  - name: filter
    cmd: [pasillo-filter, --config, "${config_dir}/filter.yaml"]
    restart: always
  - name: nav_active
    cmd: [pasillo-navigator, --method, nd, --id, nav_active, --strength, "100",
          --config, "${config_dir}/navigator.yaml"]
    restart: always
  - name: nav_standby
    cmd: [pasillo-navigator, --method, nd, --id, nav_standby, --strength, "50",
          --config, "${config_dir}/navigator.yaml"]
    restart: always
  - name: gateway
    cmd: [pasillo-gateway, --port, "${link}", --transport, uart,
          --config, "${config_dir}/gateway.yaml", --link-key, "${link_key}",
          --signing-state, "${signing_state}"]
    restart: always
  - name: viewer
    cmd: ["${viewer_program}", --headless, --max-fps, "5",
          --navigator-config, "${config_dir}/navigator.yaml"]
    restart: ${viewer_restart}
