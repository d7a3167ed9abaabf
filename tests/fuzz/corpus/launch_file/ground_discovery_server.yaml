# The Discovery Server of the discovery profile, on the ground PC:
# `fastdds discovery` (a Python front-end that starts fast-discovery-server as
# its child; the launcher stops the whole process group) listening on
# $PASILLO_DDS_INTERFACE, with a server profile limited to that address.
#   set -a; . /etc/pasillo/pasillo.env; set +a
#   pasillo launch /etc/pasillo/launch/discovery_server.yaml
args:
  server_id: "0"
  port: "11811"
processes:
  - name: discovery
    cmd: [pasillo-discovery-server, --id, "${server_id}",
          --port, "${port}", --runtime-dir, "${run_dir}"]
    restart: on-failure
