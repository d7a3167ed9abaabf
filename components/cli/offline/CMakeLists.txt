# `pasillo scip decode` and `pasillo nav offline`'s loop (with its SVG scene): the core
# over recorded logs, no DDS.
add_library(pasillo_cli_offline STATIC scip_decode.cpp nav_offline.cpp nav_offline_summary.cpp
                                       svg_scene.cpp)
target_include_directories(pasillo_cli_offline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_offline PUBLIC pasillo::core pasillo::eval pasillo_scan_log
                                          PRIVATE nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_offline)
pasillo_forbid_dependency(pasillo_cli_offline fastrtps fastcdr pasillo_idl pasillo_dds)

# Recordings (MCAP, docs/RECORDING.md): `pasillo nav offline FILE.mcap` and `pasillo nav
# replay`. The CDR bytes are read with the generated Fast DDS types and the DDS components'
# conversions, so this library links the IDL types and pasillo_dds, but never makes a
# participant. The replay picture is SVG, and PNG when OpenCV's core/imgproc/imgcodecs
# are found (the viewer is not linked).
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
add_library(pasillo_cli_recording STATIC
  recording.cpp mcap_scan_source.cpp nav_offline_open.cpp
  navigator_replay.cpp replay.cpp replay_config.cpp replay_output.cpp
  yaw_plot.cpp nav_replay_command.cpp)
if(OpenCV_FOUND)
  target_sources(pasillo_cli_recording PRIVATE yaw_plot_png.cpp)
  target_include_directories(pasillo_cli_recording SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(pasillo_cli_recording PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
else()
  target_sources(pasillo_cli_recording PRIVATE yaw_plot_no_png.cpp)
endif()
target_link_libraries(pasillo_cli_recording
  PUBLIC pasillo_cli_offline pasillo_mcap pasillo_recorded_message pasillo::dds
         pasillo_nav_selection pasillo_config
  PRIVATE nlohmann_json::nlohmann_json)
pasillo_target_warnings(pasillo_cli_recording)
