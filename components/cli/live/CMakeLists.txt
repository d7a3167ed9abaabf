# The live DDS subcommands: `pasillo topic list|echo|hz|pub` (JSON <-> topic types over
# the topic table), `pasillo laser` and `pasillo nav select`.
add_library(pasillo_cli_live STATIC live_dds.cpp topic_commands.cpp topic_json.cpp
                                    control_commands.cpp intended_readers.cpp)
target_include_directories(pasillo_cli_live PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_live PUBLIC pasillo::dds nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_live)
