# `pasillo rta`: the response-time analysis library (rta.cpp, pure) and its subcommand.
add_library(pasillo_cli_rta STATIC rta.cpp rta_command.cpp)
target_include_directories(pasillo_cli_rta PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_rta PRIVATE nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_rta)
pasillo_forbid_dependency(pasillo_cli_rta fastrtps fastcdr pasillo_idl pasillo_dds)
