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

# The firmware's task set on the F28335 (docs/RTA.md): every deadline holds with the
# deadline-monotonic priorities; the first wave's priorities made the XBee task miss.
add_test(NAME rta_f28335_tasks COMMAND pasillo rta ${PROJECT_SOURCE_DIR}/docs/rta/f28335_tasks.csv)
set_tests_properties(rta_f28335_tasks PROPERTIES
  PASS_REGULAR_EXPRESSION "navigation +1 +32 +124.566 +124.566 +0 +110.228 +yes +98.94 +yes\nall tasks meet their deadlines")
add_test(NAME rta_f28335_thesis_priorities
  COMMAND sh -c "$0 rta $1; echo exit=$?" $<TARGET_FILE:pasillo>
    ${PROJECT_SOURCE_DIR}/docs/rta/f28335_thesis_priorities.csv)
set_tests_properties(rta_f28335_thesis_priorities PROPERTIES
  PASS_REGULAR_EXPRESSION "xbee +1 +3 +10 +10 +0 +64.798 +no +miss +no\nsome tasks miss their deadlines\nexit=1")
