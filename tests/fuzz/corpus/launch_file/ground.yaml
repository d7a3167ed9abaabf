# The ground PC: a standby ND navigator (strength 50: it owns rt/yaw_cmd only
# while the companion's navigator, strength 100, is gone) and the viewer. The
# ground navigator's scans and commands cross Wi-Fi: it re-sends its last
# command every resend_ms (a lost copy is replaced within 40 ms, 7 copies in
# the gateway's 300 ms deadline), exact for a scan period, fading to neutral
# at hold_ms, neutral up to neutral_ms (1.5 s without a scan: 17 lost in a
# row), then silent (docs/DEPLOYMENT.md).
#   set -a; . /etc/pasillo/pasillo.env; set +a
#   pasillo launch /etc/pasillo/launch/ground.yaml
# The viewer opens a window when $DISPLAY is set, else it runs headless and
# writes its snapshot at the end.
# With the discovery profile, start deploy/ground/launch/discovery_server.yaml
# first (or the pasillo-discovery unit).
args:
  navigator_id: nav_ground
  navigator_strength: "50"
  navigator_identity: navigator_ground   # its certificate under the secure profile
  hold_ms: "400"
  resend_ms: "40"
  neutral_ms: "1500"
  snapshot: ${run_dir}/ground.png
  shared_config_dir: ${PASILLO_CONFIG_DIR:-${launch_dir}/../../config}
processes:
  - name: navigator
    cmd: [pasillo-navigator, --method, nd, --id, "${navigator_id}",
          --strength, "${navigator_strength}", --hold-ms, "${hold_ms}",
          --resend-ms, "${resend_ms}", --neutral-ms, "${neutral_ms}",
          --identity, "${navigator_identity}",
          --config, "${shared_config_dir}/navigator.yaml"]
    restart: on-failure
  - name: viewer
    cmd: [pasillo-viewer, --snapshot, "${snapshot}",
          --navigator-config, "${shared_config_dir}/navigator.yaml"]
    restart: on-failure
