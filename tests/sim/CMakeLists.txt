# Simulation library tests: geometry and ray casting, URG-04LX model, vehicle,
# pulse mapping, scenario files (good and bad), determinism, and closed-loop
# runs of every family through the batch runner.
pasillo_add_test(test_sim SOURCES
  test_geometry.cpp
  test_urg_sensor.cpp
  test_vehicle.cpp
  test_scenario.cpp
  test_drift_estimate.cpp
  LIBS pasillo_sim)
# Closed loop with deploy/config/*.yaml, read by the components' loader.
pasillo_add_test(test_sim_closed_loop SOURCES test_closed_loop.cpp LIBS pasillo_sim pasillo_dds)

# `pasillo sim batch` as a process (once the subcommand is part of the CLI).
if(TARGET pasillo AND EXISTS ${PROJECT_SOURCE_DIR}/components/cli/sim/sim_batch.cpp)
  find_package(nlohmann_json 3 REQUIRED)
  pasillo_add_test(test_sim_batch_cli SOURCES test_sim_batch_cli.cpp
    LIBS pasillo_sim pasillo_testkit nlohmann_json::nlohmann_json)
  target_compile_definitions(test_sim_batch_cli PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
  add_dependencies(test_sim_batch_cli pasillo)
endif()
