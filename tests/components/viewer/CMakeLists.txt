# The viewer: its rendering and keys without DDS, and the real pasillo-viewer
# process over loopback DDS (headless, and its window under Xvfb).
if(NOT PASILLO_BUILD_VIEWER)
  return()
endif()
pasillo_add_test(test_viewer_render SOURCES test_render.cpp test_keys.cpp test_param_tuner.cpp
  LIBS pasillo_viewer_render opencv_imgcodecs)
target_include_directories(test_viewer_render PRIVATE ${PROJECT_SOURCE_DIR})

pasillo_add_test(test_viewer_process SOURCES test_viewer_process.cpp
  LIBS pasillo_viewer_render pasillo_testkit_dds opencv_imgcodecs opencv_videoio)
target_include_directories(test_viewer_process PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_viewer_process PRIVATE
  PASILLO_VIEWER="$<TARGET_FILE:pasillo-viewer>")
add_dependencies(test_viewer_process pasillo-viewer)

# The viewer on a recording (--bag): MCAP files built from the real exp1.dat log,
# played by the real pasillo-viewer; and the same messages live over loopback DDS.
pasillo_add_test(test_viewer_bag SOURCES test_viewer_bag.cpp
  LIBS pasillo_viewer_render pasillo_testkit_dds pasillo_mcap pasillo_scan_log
  opencv_imgcodecs opencv_videoio opencv_imgproc)
target_include_directories(test_viewer_bag PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_viewer_bag PRIVATE
  PASILLO_VIEWER="$<TARGET_FILE:pasillo-viewer>")
add_dependencies(test_viewer_bag pasillo-viewer)

pasillo_add_test(test_viewer_bag_playback SOURCES test_bag_playback.cpp
  LIBS pasillo_viewer_node pasillo_mcap pasillo_scan_log)
target_include_directories(test_viewer_bag_playback PRIVATE ${PROJECT_SOURCE_DIR})

# The viewer tunes a real navigator in flight: keys under Xvfb step its safety radius
# (the event on the bus, no lost command, no owner change), an out-of-range step refused.
pasillo_add_test(test_viewer_tuning SOURCES test_viewer_tuning.cpp
  LIBS pasillo_viewer_render pasillo_testkit_dds opencv_imgcodecs)
target_include_directories(test_viewer_tuning PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_viewer_tuning PRIVATE
  PASILLO_VIEWER="$<TARGET_FILE:pasillo-viewer>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>")
add_dependencies(test_viewer_tuning pasillo-viewer pasillo-navigator)

# ParamSession against an in-process ParamServer: never waits, lists, steps, follows events.
pasillo_add_test(test_param_session SOURCES test_param_session.cpp
  LIBS pasillo_viewer_node pasillo_testkit_dds)
target_include_directories(test_param_session PRIVATE ${PROJECT_SOURCE_DIR})
