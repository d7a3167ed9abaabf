# `pasillo record`: its pieces (generated .msg texts against ROS 2 and the IDL, names,
# QoS YAML, file names) and real recordings of real DDS processes on loopback.
pasillo_add_test(test_record_units SOURCES test_record_units.cpp LIBS pasillo_cli_record)
target_compile_definitions(test_record_units PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_MSG_DIR="${PROJECT_BINARY_DIR}/idl/msg")

pasillo_add_test(test_record_process SOURCES test_record_process.cpp
  LIBS pasillo_testkit_dds pasillo_dds_raw pasillo_mcap)
target_compile_definitions(test_record_process PRIVATE
  PASILLO_CLI="$<TARGET_FILE:pasillo>" PASILLO_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_record_process pasillo)
