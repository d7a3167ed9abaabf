# `pasillo scip decode` and `pasillo nav offline` (with its SVG scene): the core over
# recorded logs, no DDS.
add_library(pasillo_cli_offline STATIC scip_decode.cpp nav_offline.cpp svg_scene.cpp)
target_include_directories(pasillo_cli_offline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_offline PUBLIC pasillo::core pasillo_scan_log
                                          PRIVATE nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_offline)
pasillo_forbid_dependency(pasillo_cli_offline fastrtps fastcdr pasillo_idl pasillo_dds)
