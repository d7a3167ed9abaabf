# pasillo-sim: the simulated quadcopter in real time, flown by the real DDS
# chain through a virtual URG-04LX and the firmware app (companion mode) on ptys.
find_package(CLI11 CONFIG REQUIRED)

# Scan source and the judge: no DDS, unit tested.
add_library(pasillo_sim_coupling STATIC sim_scan_source.cpp flight_judge.cpp pilot_model.cpp
  chaos_monitor.cpp chaos_control.cpp link_faults.cpp)
target_include_directories(pasillo_sim_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_sim_coupling PUBLIC pasillo_sim pasillo_urg_emulator
  pasillo_firmware_app)
pasillo_target_warnings(pasillo_sim_coupling)

add_library(pasillo_sim_flight STATIC sim_messages.cpp sim_flight.cpp sim_live_params.cpp
  external_firmware.cpp)
target_link_libraries(pasillo_sim_flight PUBLIC pasillo_sim_coupling pasillo::dds pasillo::params
  pasillo_config
  pasillo_firmware_host_port pasillo_serial pasillo::diagnostics)
pasillo_target_warnings(pasillo_sim_flight)

add_executable(pasillo-sim main.cpp)
target_link_libraries(pasillo-sim PRIVATE pasillo_sim_flight pasillo_link_key_file CLI11::CLI11)
pasillo_target_warnings(pasillo-sim)
