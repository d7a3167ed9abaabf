# The firmware: unit tests of the app over a fake HAL, the host port on ptys,
# the static RAM report for the Cortex-M4 image and the F28335 port's compile check.
pasillo_add_test(test_firmware_pwm SOURCES test_yaw_pwm.cpp LIBS pasillo_firmware_app)
pasillo_add_test(test_firmware_failsafe SOURCES test_failsafe.cpp LIBS pasillo_firmware_app)
pasillo_add_test(test_firmware_task_set SOURCES test_task_set.cpp LIBS pasillo_firmware_app)
target_compile_definitions(test_firmware_task_set PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pasillo_add_test(test_firmware_link SOURCES test_link_endpoint.cpp LIBS pasillo_firmware_app)
pasillo_add_test(test_firmware_app_companion SOURCES test_app_companion.cpp LIBS pasillo_firmware_app)
pasillo_add_test(test_firmware_app_signing SOURCES test_app_signing.cpp LIBS pasillo_firmware_app)
pasillo_add_test(test_firmware_app_standalone SOURCES test_app_standalone.cpp
  LIBS pasillo_firmware_app pasillo_urg_emulator)

# The real pasillo-firmware-host on ptys (and against pasillo-urg-emulator).
pasillo_add_test(test_firmware_host SOURCES test_firmware_host.cpp
  LIBS pasillo_firmware_app pasillo_serial pasillo_testkit)
target_compile_definitions(test_firmware_host PRIVATE
  PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_firmware_host pasillo-firmware-host pasillo-urg-emulator)

# Link signing against a rogue radio on the same channel (a third emulated XBee).
# Its flood loads both cores for a second and a half: RUN_SERIAL, so that it does not
# starve the timing figures of other process tests (as pasillo_add_test, plus that property).
if(TARGET pasillo-xbee-emulator)
  add_executable(test_firmware_rogue_injection test_rogue_injection.cpp)
  target_link_libraries(test_firmware_rogue_injection PRIVATE pasillo::core GTest::gtest
    GTest::gtest_main pasillo_firmware_app pasillo_serial pasillo_testkit)
  target_compile_definitions(test_firmware_rogue_injection PRIVATE
    PASILLO_SHARED_DIR="${PASILLO_SHARED_DIR}")
  pasillo_target_warnings(test_firmware_rogue_injection)
  gtest_discover_tests(test_firmware_rogue_injection DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "PASILLO_SHARED_DIR=${PASILLO_SHARED_DIR}" RUN_SERIAL TRUE)
  target_compile_definitions(test_firmware_rogue_injection PRIVATE
    PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>"
    PASILLO_XBEE_EMULATOR="$<TARGET_FILE:pasillo-xbee-emulator>"
    PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_firmware_rogue_injection pasillo-firmware-host pasillo-xbee-emulator)
endif()

# Static RAM of app + core for a Cortex-M4 (< 36 KiB) and no heap/exceptions/stdio.
# 36 KiB since issue 13's finding 7: the drift estimate keeps the previous scan
# (as int16 mm points) and its scratch, 2.3 KB; 36 408 B measured.
# 33 KiB since issue 12: the app flies every method through core::ScanPipeline,
# so its navigation result holds the potential command too (PotentialResult with
# its 65-point descent path, ~0.6 KB); 33268 B measured. The F28335 has 68 KiB
# of SARAM, so the budget is still the Cortex-M4 stand-in's, not the DSP's.
find_program(PASILLO_ARM_GXX arm-none-eabi-g++)
if(PASILLO_ARM_GXX)
  add_test(NAME firmware_static_ram
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/firmware_ram_report.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/firmware-ram 36864)
  set_tests_properties(firmware_static_ram PROPERTIES TIMEOUT 600)
endif()

# Issue 16: the Cortex-M4 images for qemu's mps2-an386 (firmware/port/mps2_an386); the fixture
# of the qemu.EndToEnd.* tests (tests/gateway).
if(TARGET firmware-m4)
  add_test(NAME firmware_m4_image COMMAND ${PROJECT_SOURCE_DIR}/scripts/firmware_m4.sh
    ${PROJECT_SOURCE_DIR} ${PASILLO_FIRMWARE_M4_DIR})
  set_tests_properties(firmware_m4_image PROPERTIES FIXTURES_SETUP firmware_m4 TIMEOUT 600)
  # Its linker script fails the link when malloc or operator new is pulled in.
  add_test(NAME firmware_m4_no_heap COMMAND ${PROJECT_SOURCE_DIR}/scripts/firmware_m4_no_heap_check.sh
    ${PROJECT_SOURCE_DIR} ${PASILLO_FIRMWARE_M4_DIR})
  set_tests_properties(firmware_m4_no_heap PROPERTIES FIXTURES_REQUIRED firmware_m4)
endif()

# The F28335 port: register values by hand, and every file compiled without TI's tools.
pasillo_add_test(test_firmware_f28335_registers SOURCES test_f28335_registers.cpp
  ${PROJECT_SOURCE_DIR}/firmware/port/f28335/register_values.cpp LIBS pasillo_firmware_app)
add_test(NAME firmware_f28335_compile
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/firmware_f28335_check.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/firmware-f28335-check)

# deploy/config/firmware.yaml and its loader.
pasillo_add_test(test_firmware_config SOURCES test_firmware_config.cpp
  LIBS pasillo_firmware_host_port)
target_compile_definitions(test_firmware_config PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pasillo_add_test(test_firmware_signing_config SOURCES test_firmware_signing_config.cpp
  LIBS pasillo_firmware_host_port)
target_compile_definitions(test_firmware_signing_config PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME firmware_task_costs
  COMMAND pasillo-firmware-task-costs --log ${PASILLO_SHARED_DIR}/data/real/urg04lx-breezyslam/exp1.dat --scans 50)
set_tests_properties(firmware_task_costs PROPERTIES
  PASS_REGULAR_EXPRESSION "name,priority,C_ms,T_ms,D_ms,B_ms\nlaser,4,[0-9.]+,10.000,10.000,[0-9.]+\nxbee,3,[0-9.]+,10.000,10.000,[0-9.]+\ndecode,2,[0-9.]+,124.566,124.566,[0-9.]+\nnavigation,1,[0-9.]+,124.566,124.566,0.0000")
