# The flight recorder end to end (docs/RECORDING.md, "The end-to-end test"): the real
# chain on a real log recorded with its configuration attached, checked, played back to a
# fresh chain, replayed offline, cut and recovered, and read by @mcap/core.
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_recording_e2e SOURCES test_recording_e2e.cpp
  LIBS pasillo_testkit_dds pasillo_mcap nlohmann_json::nlohmann_json)
target_compile_definitions(test_recording_e2e PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>"
  PASILLO_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_recording_e2e pasillo pasillo-urg-emulator pasillo-laser pasillo-filter
  pasillo-navigator)

# nav replay's choice among the recorded navigator configurations (no DDS).
pasillo_add_test(test_replay_config SOURCES test_replay_config.cpp
  LIBS pasillo_cli_recording pasillo_testkit_dds)
