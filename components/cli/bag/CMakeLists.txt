# `pasillo bag info|export|check|recover`: MCAP recordings through the streaming
# reader (pasillo_mcap); export decodes CDR with the generated types of the topic
# table and writes them with `pasillo topic echo`'s to_json (pasillo_cli_live).
add_library(pasillo_cli_bag STATIC bag_open.cpp csv_row.cpp message_json.cpp bag_info.cpp
                                   bag_export.cpp bag_check.cpp bag_recover.cpp bag_command.cpp)
target_include_directories(pasillo_cli_bag PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_bag PUBLIC CLI11::CLI11 pasillo_mcap pasillo_recorded_message
                                      PRIVATE pasillo_cli_live nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_bag)
