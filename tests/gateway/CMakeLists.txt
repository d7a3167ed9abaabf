# The gateway and the XBee emulator: link logic on a fake clock, conversions and
# settings, one virtual radio in process; then the real processes on ptys.
pasillo_add_test(test_gateway_link
  SOURCES test_setpoint_scheduler.cpp test_link_session.cpp test_link_session_signing.cpp
    test_command_order.cpp
  LIBS pasillo_gateway_link)
# The link library is free of DDS: its test binary needs no Fast DDS library.
add_test(NAME gateway_link_without_dds
  COMMAND sh -c "readelf -d \"$1\" | grep NEEDED; ! readelf -d \"$1\" | grep -E 'NEEDED.*(fastrtps|fastcdr)'"
          sh $<TARGET_FILE:test_gateway_link>)
pasillo_add_test(test_link_conversions SOURCES test_link_conversions.cpp
  LIBS pasillo_link_conversions pasillo::dds)
target_compile_definitions(test_link_conversions PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

pasillo_add_test(test_xbee_radio SOURCES test_xbee_radio.cpp LIBS pasillo_xbee_emulator)

if(TARGET pasillo_testkit_dds)
  pasillo_add_test(test_gateway_process SOURCES test_gateway_process.cpp
    LIBS pasillo_testkit_dds pasillo_serial)
  target_compile_definitions(test_gateway_process PRIVATE
    PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>"
    PASILLO_XBEE_EMULATOR="$<TARGET_FILE:pasillo-xbee-emulator>")
  add_dependencies(test_gateway_process pasillo-gateway pasillo-xbee-emulator)
endif()

# End to end with the firmware on the host (issue 4, section 5).
if(TARGET pasillo_testkit_dds AND TARGET pasillo-firmware-host)
  pasillo_add_test(test_end_to_end SOURCES test_end_to_end.cpp
    LIBS pasillo_testkit_dds pasillo_serial pasillo::firmware_app)
  target_compile_definitions(test_end_to_end PRIVATE
    PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>"
    PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>"
    PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
    PASILLO_XBEE_EMULATOR="$<TARGET_FILE:pasillo-xbee-emulator>")
  add_dependencies(test_end_to_end pasillo-gateway pasillo-firmware-host pasillo-urg-emulator
    pasillo-xbee-emulator)
  # Issue 16: the same tests with the Cortex-M4 image in qemu's mps2-an386 (processor in the
  # loop; scripts/firmware_qemu.sh stands in for pasillo-firmware-host), as qemu.EndToEnd.*:
  # companion pulses, the failsafe on gateway loss (also measured over repeated kills on the
  # board's clock) and standalone on exp1.dat. The fixture firmware_m4_image builds the image.
  find_program(PASILLO_QEMU_ARM qemu-system-arm)
  if(PASILLO_QEMU_ARM AND TARGET firmware-m4)
    gtest_discover_tests(test_end_to_end DISCOVERY_TIMEOUT 60 TEST_PREFIX qemu.
      TEST_FILTER "EndToEnd.YawCommand*:EndToEnd.GatewayLoss*:EndToEnd.Standalone*:EndToEnd.Failsafe*"
      # One variable per property: a list here would be split into properties.
      PROPERTIES ENVIRONMENT "PASILLO_FIRMWARE_PROGRAM=${PROJECT_SOURCE_DIR}/scripts/firmware_qemu.sh"
        ENVIRONMENT_MODIFICATION "PASILLO_FIRMWARE_M4_DIR=set:${PASILLO_FIRMWARE_M4_DIR}"
        FIXTURES_REQUIRED firmware_m4 TIMEOUT 300)
  endif()
endif()

# `pasillo topic echo/pub` of the two gateway topic types (the CLI's JSON code, compiled in).
pasillo_add_test(test_gateway_topic_json SOURCES test_topic_json.cpp LIBS pasillo_cli_live)
