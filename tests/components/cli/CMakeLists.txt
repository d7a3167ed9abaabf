# The live `pasillo` commands (topic list/echo/hz/pub, laser, nav select) run as real
# processes against this test's own participant, over loopback DDS.
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_cli_live SOURCES test_cli_live.cpp
  LIBS pasillo::dds pasillo_testkit nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_live PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_cli_live pasillo)

# `pasillo rta`: the response-time analysis library (the thesis's figures, a hand-worked
# example, a brute-force scheduler) and the real process (formats, exit codes, bad tables).
pasillo_add_test(test_rta_analysis SOURCES test_rta_analysis.cpp LIBS pasillo_cli_rta)
target_compile_definitions(test_rta_analysis PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pasillo_add_test(test_cli_rta SOURCES test_cli_rta.cpp
  LIBS pasillo_testkit nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_rta PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_cli_rta pasillo)
