# `pasillo nav replay` and `pasillo nav offline FILE.mcap` as real processes over
# recordings built from the real log exp1.dat (docs/RECORDING.md, "What-if replay").
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_nav_replay SOURCES test_nav_replay.cpp
  LIBS pasillo::dds pasillo_mcap pasillo_scan_log pasillo_testkit nlohmann_json::nlohmann_json)
target_compile_definitions(test_nav_replay PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_nav_replay pasillo)

# The real pasillo-navigator fed over loopback DDS from a recording, recorded, replayed.
pasillo_add_test(test_replay_real_navigator SOURCES test_replay_real_navigator.cpp
  LIBS pasillo_cli_recording pasillo_testkit_dds nlohmann_json::nlohmann_json)
target_compile_definitions(test_replay_real_navigator PRIVATE
  PASILLO_CLI="$<TARGET_FILE:pasillo>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>")
add_dependencies(test_replay_real_navigator pasillo pasillo-navigator)
