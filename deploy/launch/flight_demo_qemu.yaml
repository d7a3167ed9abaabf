# The flight demo with the firmware on an emulated Cortex-M4 (issue 16):
# flight_demo.yaml's chain (laser driver, median filter, ND navigator, gateway),
# but the pulse the simulated F450 flies is the one of the firmware image in
# qemu's mps2-an386 (scripts/firmware_qemu.sh, companion image): the gateway
# talks to its link UART over a socat pty pair, and pasillo-sim follows the
# image's debug log (--external-firmware-log) instead of its in-process app.
# Build first: the image (cmake --build build --target firmware-m4). Ends with
# the flight (exit 0 on success, 1 on failure).
#   pasillo launch deploy/launch/flight_demo_qemu.yaml --arg scenario=.../gap.yaml
args:
  scenario: ${launch_dir}/../../sim/scenarios/two_obstacles.yaml
  seed: "1"
  method: nd
  out: ${launch_dir}/../../out/flight-qemu   # /out/ is in .gitignore
  time_limit_s: "0"                          # 0: the scenario's
  speed_m_s: "-1"                            # < 0: the scenario's
  wait_for_link_s: "60"                      # [s] the chain's start-up allowance
  config_dir: ${launch_dir}/../config
  images: ${launch_dir}/../../build/firmware-m4
processes:
  - name: out
    cmd: [mkdir, -p, "${out}"]
    ready: {path: "${out}", timeout_s: 10}
    restart: never
  - name: line
    cmd: [socat, "pty,raw,echo=0,link=${run_dir}/link-gw", "pty,raw,echo=0,link=${run_dir}/link-fw"]
    ready: {path: "${run_dir}/link-fw", timeout_s: 10}
    restart: never
  - name: firmware
    cmd: ["${launch_dir}/../../scripts/firmware_qemu.sh", --link, "${run_dir}/link-fw",
          --mode, companion, --images, "${images}", --pwm-log, "${run_dir}/firmware_pwm.csv",
          --debug-log, "${out}/firmware_debug.log"]
    ready: {path: "${run_dir}/firmware_pwm.csv", timeout_s: 20}   # written at the boot line
    restart: never
  - name: sim
    cmd: [pasillo-sim, --scenario, "${scenario}", --seed, "${seed}",
          --laser-link, "${run_dir}/urg", --link, "${run_dir}/sim-link",
          --external-firmware-log, "${out}/firmware_debug.log",
          --trajectory, "${out}/trajectory.csv", --config, "${config_dir}/firmware.yaml",
          --time-limit-s, "${time_limit_s}", --speed-m-s, "${speed_m_s}",
          --wait-for-link-s, "${wait_for_link_s}"]
    ready: {path: "${run_dir}/urg", timeout_s: 20}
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
    cmd: [pasillo-gateway, --port, "${run_dir}/link-gw", --transport, uart,
          --config, "${config_dir}/gateway.yaml"]
    restart: on-failure
