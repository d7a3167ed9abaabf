# pasillo-viewer: the ground station (issue 6). The rendering is a library of
# its own (a pure function of a ViewModel to a cv::Mat), tested without DDS;
# the node and the main loop sit on top.
# The settings and their parameter tables: no OpenCV, no DDS (`pasillo config describe`).
add_library(pasillo_viewer_params STATIC viewer_params.cpp)
target_include_directories(pasillo_viewer_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_viewer_params PUBLIC pasillo::core pasillo_config)
pasillo_target_warnings(pasillo_viewer_params)
pasillo_forbid_dependency(pasillo_viewer_params fastrtps fastcdr pasillo_idl pasillo_dds)

# The rest needs OpenCV: left out with PASILLO_BUILD_VIEWER=OFF (the companion board).
if(NOT PASILLO_BUILD_VIEWER)
  return()
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)
find_package(CLI11 CONFIG REQUIRED)

add_library(pasillo_viewer_render STATIC
  render.cpp
  render_status.cpp
  render_world.cpp
  render_tuning.cpp
  param_tuner.cpp
  labels.cpp
  keys.cpp
  bag_control.cpp
  field_estimate.cpp)
target_include_directories(pasillo_viewer_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(pasillo_viewer_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(pasillo_viewer_render PUBLIC pasillo::dds pasillo::diagnostics
  pasillo_viewer_params opencv_core opencv_imgproc)
pasillo_target_warnings(pasillo_viewer_render)

# The live loop (DDS) and the recording player (MCAP, no participant) share the
# per-message handlers (latest_samples), the frame pipeline and the frame sinks.
add_library(pasillo_viewer_node STATIC
  latest_samples.cpp
  frame_pipeline.cpp
  frame_sinks.cpp
  frame_output.cpp
  viewer_node.cpp
  viewer_app.cpp
  param_session.cpp
  bag_player.cpp
  bag_app.cpp)
target_link_libraries(pasillo_viewer_node PUBLIC pasillo_viewer_render pasillo::params pasillo_mcap
  pasillo_recorded_message opencv_imgcodecs opencv_videoio opencv_highgui)
pasillo_target_warnings(pasillo_viewer_node)

add_executable(pasillo-viewer main.cpp)
target_link_libraries(pasillo-viewer PRIVATE pasillo_viewer_node CLI11::CLI11)
pasillo_target_warnings(pasillo-viewer)
