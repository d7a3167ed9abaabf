# `pasillo launch`: the real process supervising real processes (order, readiness,
# prefixed output, restarts with back-off, required processes, shutdown, /dev/shm).
pasillo_add_test(test_launch SOURCES test_launch.cpp LIBS pasillo_testkit)
target_compile_definitions(test_launch PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_launch pasillo)

# The product's own launch file (deploy/launch/replay.yaml): the real DDS chain under
# `pasillo launch`, read on rt/yaw_cmd, stopped with SIGINT.
pasillo_add_test(test_launch_chain SOURCES test_launch_chain.cpp LIBS pasillo_testkit_dds)
target_compile_definitions(test_launch_chain PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_launch_chain pasillo pasillo-urg-emulator pasillo-laser pasillo-filter
  pasillo-navigator)
