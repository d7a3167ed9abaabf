# The host port: the app on Linux with its SCI ports on serial devices/ptys
# and its PWM logged as CSV.
find_package(yaml-cpp REQUIRED)
add_library(pasillo_firmware_host_port STATIC host_hal.cpp firmware_config_loader.cpp
  host_options.cpp)
target_include_directories(pasillo_firmware_host_port PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_firmware_host_port PUBLIC pasillo_firmware_app pasillo_serial pasillo_link_key_file
  pasillo_yaml_section pasillo_config
  PRIVATE yaml-cpp)
pasillo_target_warnings(pasillo_firmware_host_port)

add_executable(pasillo-firmware-host main.cpp)
target_link_libraries(pasillo-firmware-host PRIVATE pasillo_firmware_host_port)
pasillo_target_warnings(pasillo-firmware-host)

# Cost of each task's work on this host, as the CSV `pasillo rta` reads.
add_executable(pasillo-firmware-task-costs task_costs_main.cpp)
target_link_libraries(pasillo-firmware-task-costs PRIVATE pasillo_firmware_app pasillo_urg_emulator)
pasillo_target_warnings(pasillo-firmware-task-costs)
