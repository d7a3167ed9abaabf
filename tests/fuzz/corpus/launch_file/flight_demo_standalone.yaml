# The flight demo in the firmware's standalone mode: pasillo-sim flies a
# simulated F450 through a scenario in real time with the firmware app flying on
# its own, as the thesis's on-chip mode: its SCIP session on the virtual
# URG-04LX's pty, its median filter and navigator (the host's tuned
# navigator.yaml and filter.yaml), its yaw ePWM; the gateway on the link UART
# pty relays the firmware's telemetry; a headless viewer records the flight.
# No laser, filter or navigator process. Ends with the flight (exit 0 on
# success, 1 on failure).
#   pasillo launch deploy/launch/flight_demo_standalone.yaml --arg scenario=.../gap.yaml
args:
  scenario: ${launch_dir}/../../sim/scenarios/two_obstacles.yaml
  seed: "1"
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
  - name: sim
    cmd: [pasillo-sim, --scenario, "${scenario}", --seed, "${seed}",
          --laser-link, "${run_dir}/urg", --link, "${run_dir}/link",
          --trajectory, "${out}/trajectory.csv", --config, "${config_dir}/firmware.yaml",
          --time-limit-s, "${time_limit_s}", --speed-m-s, "${speed_m_s}",
          --wait-for-link-s, "${wait_for_link_s}", --standalone,
          --navigator-config, "${config_dir}/navigator.yaml",
          --filter-config, "${config_dir}/filter.yaml"]
    ready: {path: "${run_dir}/urg", timeout_s: 20}   # made last: both ptys are up
    restart: never
    required: true
  - name: gateway
    cmd: [pasillo-gateway, --port, "${run_dir}/link", --transport, uart,
          --config, "${config_dir}/gateway.yaml"]
    restart: on-failure
  - name: viewer
    cmd: [pasillo-viewer, --headless, --video, "${out}/flight.avi",
          --snapshot, "${out}/flight.png", --navigator-config, "${config_dir}/navigator.yaml"]
    restart: on-failure
