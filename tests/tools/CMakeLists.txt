# Host tools: the recorded-log reader and the `pasillo` command line.
find_package(ZLIB REQUIRED)
pasillo_add_test(test_scan_log SOURCES test_scan_log.cpp LIBS pasillo_scan_log ZLIB::ZLIB)
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_cli pasillo)

# Bad input as a user meets it: the real programs with bad options, files and devices
# (docs/RELIABILITY.md).
set(bad_input_programs pasillo pasillo-laser pasillo-filter pasillo-navigator pasillo-gateway
  pasillo-firmware-host pasillo-viewer pasillo-sim pasillo-urg-emulator pasillo-xbee-emulator)
pasillo_add_test(test_bad_input SOURCES test_bad_input.cpp LIBS pasillo_testkit)
target_compile_definitions(test_bad_input PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_CLI="$<TARGET_FILE:pasillo>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>"
  PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>"
  PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>"
  PASILLO_VIEWER="$<TARGET_FILE:pasillo-viewer>"
  PASILLO_SIM="$<TARGET_FILE:pasillo-sim>"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_XBEE_EMULATOR="$<TARGET_FILE:pasillo-xbee-emulator>")
add_dependencies(test_bad_input ${bad_input_programs})

# The ROS 2 package of pasillo's types (idl/ -> build/idl/ros2/pasillo) against the IDL,
# read by ROS's own parsers (python3-rosidl): fields, bounds, constants, naming rules,
# package.xml and CMakeLists.txt (docs/ROS2.md).
# Debian's python3, which sees python3-rosidl (a pyenv python earlier on PATH does not).
find_program(PASILLO_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME ros2_package COMMAND ${PASILLO_DEBIAN_PYTHON3}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_ros2_package.py --idl-root ${PROJECT_SOURCE_DIR}/idl
  --package-dir ${PASILLO_ROS2_PACKAGE_DIR} --msg-dir ${CMAKE_BINARY_DIR}/idl/msg
  ${PASILLO_IDL_FILES})
