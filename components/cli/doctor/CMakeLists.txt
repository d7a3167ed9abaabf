# `pasillo doctor`: what is wrong with a running system (docs/DOCTOR.md): discovery
# (identity, QoS), rt/diagnostics, clocks, shared-memory leftovers, security mismatches.
add_library(pasillo_cli_doctor STATIC doctor_command.cpp discovery_graph.cpp qos_compat.cpp
                                      diagnostics_watch.cpp shm_leftovers.cpp doctor_checks.cpp
                                      doctor_report.cpp)
target_include_directories(pasillo_cli_doctor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_doctor PUBLIC pasillo_cli_live nlohmann_json::nlohmann_json
                                                CLI11::CLI11)
pasillo_target_warnings(pasillo_cli_doctor)
