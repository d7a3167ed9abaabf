# pasillo_sim: the 2D simulation library (world, URG-04LX model, vehicle,
# scenario files, closed loop over the core filter and navigator, batch runs).
find_package(yaml-cpp REQUIRED)
add_library(pasillo_sim STATIC
  geometry.cpp
  world.cpp
  expression.cpp
  urg_sensor.cpp
  vehicle.cpp
  sim_params.cpp
  scenario.cpp
  closed_loop.cpp
  batch_runner.cpp
  pulse_epwm.cpp
  firmware_loop.cpp)
add_library(pasillo::sim ALIAS pasillo_sim)
# The yaw set-point -> pulse mapping is the firmware's (firmware/app/yaw_pwm).
target_link_libraries(pasillo_sim PUBLIC pasillo::core pasillo_firmware_app PRIVATE yaml-cpp)
target_compile_definitions(pasillo_sim PUBLIC
  PASILLO_SIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  PASILLO_SIM_DEPLOY_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config")
pasillo_target_warnings(pasillo_sim)
