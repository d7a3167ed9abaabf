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

# The arm64 build on the wire (docs/ARM64.md): this machine's emulator and participant with
# the arm64 laser, filter and navigator of a cross build (scripts/cross_arm64.sh) under
# qemu-user (with that build's tests/kit socket shim). Registered when PASILLO_ARM64_BIN_DIR
# names that build's bin/ folder.
set(PASILLO_ARM64_BIN_DIR "" CACHE PATH "bin/ of the arm64 cross build, for test_chain_arm64")
set(PASILLO_ARM64_SYSROOT "${PROJECT_SOURCE_DIR}/out/sysroot-arm64" CACHE PATH "The arm64 sysroot")
if(PASILLO_ARM64_BIN_DIR AND NOT CMAKE_CROSSCOMPILING)
  find_program(PASILLO_QEMU_AARCH64 qemu-aarch64-static REQUIRED)
  pasillo_add_test(test_chain_arm64 SOURCES test_chain_arm64.cpp LIBS pasillo_testkit_dds)
  target_compile_definitions(test_chain_arm64 PRIVATE
    PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
    PASILLO_ARM64_BIN_DIR="${PASILLO_ARM64_BIN_DIR}"
    PASILLO_ARM64_EMULATOR="${PASILLO_QEMU_AARCH64} -L ${PASILLO_ARM64_SYSROOT} -E LD_PRELOAD=${PASILLO_ARM64_BIN_DIR}/../tests/kit/libpasillo_qemu_socket_shim.so"
    PASILLO_ARM64_TIME_SCALE="${PASILLO_TEST_TIME_SCALE}")
  add_dependencies(test_chain_arm64 pasillo-urg-emulator)
endif()
