# pasillo-gateway: DDS <-> the firmware over XBee API frames (radio or direct UART).
# The link logic (scheduling, delivery, framing) is a library of its own so that it
# is tested with a fake clock and without DDS or a device: it must not link Fast DDS
# (checked on the link graph here, and on the test binary by gateway_link_without_dds).
add_library(pasillo_gateway_link STATIC
  gateway_config.cpp
  setpoint_scheduler.cpp
  delivery_tracker.cpp
  link_session.cpp
  signing_state_file.cpp)
target_link_libraries(pasillo_gateway_link PUBLIC pasillo::core pasillo_serial pasillo_link_key_file
  pasillo_config pasillo_diagnostics_params)
target_include_directories(pasillo_gateway_link PUBLIC ${PROJECT_SOURCE_DIR})
pasillo_target_warnings(pasillo_gateway_link)
pasillo_forbid_dependency(pasillo_gateway_link fastrtps fastcdr pasillo_idl pasillo_dds)

find_package(CLI11 CONFIG REQUIRED)
add_library(pasillo_gateway_node STATIC gateway_node.cpp gateway_diagnostics.cpp)
target_link_libraries(pasillo_gateway_node PUBLIC pasillo_gateway_link pasillo_link_conversions pasillo::dds
  pasillo::params pasillo::diagnostics)
pasillo_target_warnings(pasillo_gateway_node)

add_executable(pasillo-gateway main.cpp)
target_link_libraries(pasillo-gateway PRIVATE pasillo_gateway_node CLI11::CLI11)
pasillo_target_warnings(pasillo-gateway)
