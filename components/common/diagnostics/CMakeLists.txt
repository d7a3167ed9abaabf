# Diagnostics as ROS 2 does them (docs/DIAGNOSTICS.md): the thresholds' parameter
# tables (pasillo_diagnostics_params, no DDS: the gateway's configuration uses them),
# and pasillo_diagnostics: status builder, FrequencyStatus, LatencyWindow, the
# updater and its rt/diagnostics publisher, the consumer's table and monitor.
add_library(pasillo_diagnostics_params STATIC diagnostics_params.cpp)
target_include_directories(pasillo_diagnostics_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_diagnostics_params PUBLIC pasillo::core)
pasillo_target_warnings(pasillo_diagnostics_params)

add_library(pasillo_diagnostics STATIC
  status_builder.cpp
  frequency_status.cpp
  latency_window.cpp
  counter_window.cpp
  updater.cpp
  diagnostics_publisher.cpp
  diagnostics_table.cpp
  diagnostics_monitor.cpp
  scan_consumer_diagnostics.cpp)
add_library(pasillo::diagnostics ALIAS pasillo_diagnostics)
target_link_libraries(pasillo_diagnostics PUBLIC pasillo::dds pasillo_diagnostics_params)
pasillo_target_warnings(pasillo_diagnostics)
