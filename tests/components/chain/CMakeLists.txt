# The chain as separate processes: emulator -> laser -> filter -> navigators,
# and the runtime swap of navigators.
pasillo_add_test(test_chain SOURCES test_chain.cpp LIBS pasillo::dds pasillo_testkit)
target_compile_definitions(test_chain PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>")
add_dependencies(test_chain pasillo-urg-emulator pasillo-laser pasillo-filter pasillo-navigator)

pasillo_add_test(test_laser_process SOURCES test_laser_process.cpp LIBS pasillo::dds pasillo_testkit)
target_compile_definitions(test_laser_process PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>")
add_dependencies(test_laser_process pasillo-urg-emulator pasillo-laser pasillo-navigator)

# One pipeline on every host: nav offline, the DDS chain, the firmware host and the
# simulator give the same yaw set-point for every scan (issue 12).
pasillo_add_test(test_pipeline_equivalence SOURCES test_pipeline_equivalence.cpp
  LIBS pasillo::dds pasillo_testkit pasillo_sim pasillo_urg_emulator pasillo_serial)
target_compile_definitions(test_pipeline_equivalence PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_CLI="$<TARGET_FILE:pasillo>"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>"
  PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>")
target_include_directories(test_pipeline_equivalence PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_pipeline_equivalence pasillo pasillo-urg-emulator pasillo-laser
  pasillo-filter pasillo-navigator pasillo-firmware-host)
