# The companion board on the quadcopter: the URG-04LX driver, the median
# filter, the primary ND navigator (owner of rt/yaw_cmd, strength 100) and the
# gateway to the F28335 over the XBee radio, and the flight recorder (every topic
# into a new timestamped MCAP file under recordings_dir, with the configuration
# files flown as attachments; the read-only observer identity with the secure
# profile). The ground PC runs the standby navigator
# and the viewer (deploy/ground/launch/ground.yaml).
#   set -a; . /etc/pasillo/pasillo.env; set +a
#   pasillo launch /etc/pasillo/launch/flight.yaml --arg laser_port=/dev/ttyACM0
# The systemd units (deploy/systemd/) run the same processes without a launcher.
args:
  laser_port: /dev/ttyACM0
  radio_port: /dev/ttyUSB0
  transport: xbee                      # xbee (radio) | uart (wired to the F28335's SCI)
  navigator_id: nav_main
  navigator_strength: "100"
  navigator_restart: on-failure
  shared_config_dir: ${PASILLO_CONFIG_DIR:-${launch_dir}/../../config}
  recordings_dir: ${PASILLO_RECORDINGS_DIR:-/var/lib/pasillo/recordings}
processes:
  - name: laser
    cmd: [pasillo-laser, --port, "${laser_port}", --config, "${shared_config_dir}/laser.yaml"]
    restart: on-failure
  - name: filter
    cmd: [pasillo-filter, --config, "${shared_config_dir}/filter.yaml"]
    restart: on-failure
  - name: navigator
    cmd: [pasillo-navigator, --method, nd, --id, "${navigator_id}",
          --strength, "${navigator_strength}", --config, "${shared_config_dir}/navigator.yaml"]
    restart: ${navigator_restart}
  - name: gateway
    cmd: [pasillo-gateway, --port, "${radio_port}", --transport, "${transport}",
          --config, "${shared_config_dir}/gateway.yaml"]
    restart: on-failure
  - name: record
    cmd: [pasillo, record, --all, --identity, observer, -o, "${recordings_dir}/",
          --split-duration, "600", --min-free-mb, "500",
          --attach, "${shared_config_dir}/navigator.yaml", --attach, "${shared_config_dir}/filter.yaml",
          --attach, "${shared_config_dir}/laser.yaml", --attach, "${shared_config_dir}/gateway.yaml"]
    restart: on-failure
