# DDS foundation and pasillo-filter tests: conversions and YAML loading (unit),
# the loopback profile's sockets and locators, and the real filter process over
# loopback DDS on a fresh domain id per test.
pasillo_add_test(test_dds_common
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_conversions.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_config.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_shutdown_signal.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_participant_environment.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_yaml_section.cpp
  LIBS pasillo::dds pasillo_test_support pasillo_testkit)
target_compile_definitions(test_dds_common PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

pasillo_add_test(test_dds_loopback
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_loopback_profile.cpp
  LIBS pasillo::dds pasillo_testkit)
target_compile_definitions(test_dds_loopback PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

pasillo_add_test(test_filter_component
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_filter_component.cpp
  LIBS pasillo::dds pasillo_test_support pasillo_testkit)
target_compile_definitions(test_filter_component PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_FILTER_EXE="$<TARGET_FILE:pasillo-filter>")
add_dependencies(test_filter_component pasillo-filter)
