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

# The secure profile's observer identity (the security tests' material and helpers).
find_program(PASILLO_OPENSSL openssl)
find_program(PASILLO_FLOCK flock)
if(PASILLO_OPENSSL AND PASILLO_FLOCK)
  pasillo_add_test(test_record_secure SOURCES test_record_secure.cpp
    LIBS pasillo_testkit_dds pasillo_mcap)
  target_compile_definitions(test_record_secure PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>"
    PASILLO_SECURITY_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/security"
    PASILLO_SECURITY_MATERIAL="${CMAKE_CURRENT_BINARY_DIR}/material")
  add_dependencies(test_record_secure pasillo)
endif()

# The real chain (emulator -> laser -> filter) recorded, and its rt/scan played to a new filter.
pasillo_add_test(test_record_chain SOURCES test_record_chain.cpp LIBS pasillo_testkit_dds pasillo_mcap)
target_compile_definitions(test_record_chain PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>")
add_dependencies(test_record_chain pasillo pasillo-urg-emulator pasillo-laser pasillo-filter)

# The measurement source of measure_recorder.sh (docs/RECORDING.md, "Figures").
find_package(CLI11 CONFIG REQUIRED)
add_executable(record_bench_source record_bench_source.cpp)
target_link_libraries(record_bench_source PRIVATE pasillo::dds CLI11::CLI11)
pasillo_target_warnings(record_bench_source)
