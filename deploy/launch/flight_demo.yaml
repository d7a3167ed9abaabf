# The flight demo: pasillo-sim flies a simulated F450 through a scenario in
# real time, and the real chain flies it as on the quadcopter: the laser driver
# on the virtual URG-04LX's pty, the median filter, an ND navigator and the
# gateway on the firmware's link UART pty; a headless viewer records the
# flight's video and `pasillo record` every topic into ${out}/flight.mcap (with
# the configuration files used attached). The
# launch ends with the flight (pasillo-sim is required: exit 0 on success, 1 on
# failure).
#   pasillo launch deploy/launch/flight_demo.yaml --arg scenario=.../gap.yaml --arg seed=2
args:
  scenario: ${launch_dir}/../../sim/scenarios/two_obstacles.yaml
  seed: "1"
  method: nd
  out: ${launch_dir}/../../out/flight   # /out/ is in .gitignore
  time_limit_s: "0"                     # 0: the scenario's
  speed_m_s: "-1"                       # < 0: the scenario's
  wait_for_link_s: "60"                 # [s] the chain's start-up allowance
  config_dir: ${launch_dir}/../config
processes:
  - name: out
    cmd: [mkdir, -p, "${out}"]
    ready: {path: "${out}", timeout_s: 10}
    restart: never
  - name: record
    cmd: [pasillo, record, --all, -o, "${out}/flight.mcap", --min-free-mb, "200",
          --attach, "${config_dir}/navigator.yaml", --attach, "${config_dir}/filter.yaml",
          --attach, "${config_dir}/laser.yaml", --attach, "${config_dir}/gateway.yaml",
          --attach, "${config_dir}/firmware.yaml"]
    restart: on-failure
  - name: sim
    cmd: [pasillo-sim, --scenario, "${scenario}", --seed, "${seed}",
          --laser-link, "${run_dir}/urg", --link, "${run_dir}/link",
          --trajectory, "${out}/trajectory.csv", --config, "${config_dir}/firmware.yaml",
          --time-limit-s, "${time_limit_s}", --speed-m-s, "${speed_m_s}",
          --wait-for-link-s, "${wait_for_link_s}"]
    ready: {path: "${run_dir}/urg", timeout_s: 20}   # made last: both ptys are up
    restart: never
    required: true
  - name: laser
    cmd: [pasillo-laser, --port, "${run_dir}/urg", --config, "${config_dir}/laser.yaml"]
    restart: on-failure
  - name: filter
    cmd: [pasillo-filter, --config, "${config_dir}/filter.yaml"]
    restart: on-failure
  - name: navigator
    cmd: [pasillo-navigator, --method, "${method}", --id, nav_main,
          --config, "${config_dir}/navigator.yaml"]
    restart: on-failure
  - name: gateway
    cmd: [pasillo-gateway, --port, "${run_dir}/link", --transport, uart,
          --config, "${config_dir}/gateway.yaml"]
    restart: on-failure
  - name: viewer
    cmd: [pasillo-viewer, --headless, --video, "${out}/flight.avi",
          --snapshot, "${out}/flight.png", --navigator-config, "${config_dir}/navigator.yaml"]
    restart: on-failure
