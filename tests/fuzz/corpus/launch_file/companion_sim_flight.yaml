# The companion board's processes flying the simulator instead of the
# hardware: pasillo-sim stands in for the URG-04LX, the F28335 and the
# airframe (ptys for the laser and the link UART), and the chain is the one of
# flight.yaml. Used for rehearsals on the bench and by the two-host test
# (tests/deploy/), with the ground PC's launch on the other host.
#   set -a; . deploy/companion/pasillo.env; set +a
#   pasillo launch deploy/companion/launch/sim_flight.yaml --arg scenario=sim/scenarios/gallery.yaml
# Ends with the flight (pasillo-sim is required: exit 0 on success).
args:
  scenario: ${launch_dir}/../../../sim/scenarios/gallery.yaml
  seed: "3"
  out: ${run_dir}
  wait_for_link_s: "60"
  navigator_id: nav_main
  navigator_strength: "100"
  navigator_restart: on-failure
  shared_config_dir: ${PASILLO_CONFIG_DIR:-${launch_dir}/../../config}
processes:
  - name: sim
    cmd: [pasillo-sim, --scenario, "${scenario}", --seed, "${seed}",
          --laser-link, "${run_dir}/urg", --link, "${run_dir}/link",
          --trajectory, "${out}/trajectory.csv", --config, "${shared_config_dir}/firmware.yaml",
          --wait-for-link-s, "${wait_for_link_s}"]
    ready: {path: "${run_dir}/urg", timeout_s: 20}
    restart: never
    required: true
  - name: laser
    cmd: [pasillo-laser, --port, "${run_dir}/urg", --config, "${shared_config_dir}/laser.yaml"]
    restart: on-failure
  - name: filter
    cmd: [pasillo-filter, --config, "${shared_config_dir}/filter.yaml"]
    restart: on-failure
  - name: navigator
    cmd: [pasillo-navigator, --method, nd, --id, "${navigator_id}",
          --strength, "${navigator_strength}", --config, "${shared_config_dir}/navigator.yaml"]
    restart: ${navigator_restart}
  - name: gateway
    cmd: [pasillo-gateway, --port, "${run_dir}/link", --transport, uart,
          --config, "${shared_config_dir}/gateway.yaml"]
    restart: on-failure
