# The DDS chain over a recorded scan log, without hardware: a virtual URG-04LX
# replaying the log on a pty, the laser driver, the median filter and an ND
# navigator. `pasillo launch deploy/launch/replay.yaml` (Ctrl-C stops all);
# watch it with `pasillo topic echo rt/yaw_cmd` or `pasillo topic hz rt/scan`.
args:
  log: ${PASILLO_SHARED_DIR:-${launch_dir}/../../../shared}/data/real/urg04lx-breezyslam/exp1.dat
  method: nd
  config_dir: ${launch_dir}/../config
processes:
  - name: urg
    cmd: [pasillo-urg-emulator, --log, "${log}", --pty-link, "${run_dir}/urg"]
    ready: {path: "${run_dir}/urg", timeout_s: 10}
    restart: on-failure
  - name: laser
    cmd: [pasillo-laser, --port, "${run_dir}/urg", --config, "${config_dir}/laser.yaml"]
    restart: on-failure
  - name: filter
    cmd: [pasillo-filter, --config, "${config_dir}/filter.yaml"]
    restart: on-failure
  - name: navigator
    cmd: [pasillo-navigator, --method, "${method}", --id, nav_main, --config, "${config_dir}/navigator.yaml"]
    restart: on-failure
