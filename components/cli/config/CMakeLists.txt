# `pasillo config describe`: every component's parameter table, from the tables
# themselves (core, firmware, gateway, laser, filter, navigator, simulator, viewer): no DDS.
add_library(pasillo_cli_config STATIC config_command.cpp)
target_include_directories(pasillo_cli_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_config PRIVATE pasillo::core pasillo_config pasillo_gateway_link
  pasillo_firmware_app pasillo_sim pasillo_viewer_params)
pasillo_target_warnings(pasillo_cli_config)
pasillo_forbid_dependency(pasillo_cli_config fastrtps fastcdr pasillo_idl pasillo_dds)
