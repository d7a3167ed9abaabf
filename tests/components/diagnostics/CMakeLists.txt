# rt/diagnostics: the library's unit tests (time injected) and, in the process
# tests, the real components' statuses going WARN/ERROR/STALE.
pasillo_add_test(test_diagnostics
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_frequency_status.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_updater_and_table.cpp
  LIBS pasillo::diagnostics)
pasillo_add_test(test_laser_diagnostics
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_laser_expected_rate.cpp
  LIBS pasillo_laser_node)

if(TARGET pasillo_testkit_dds AND TARGET pasillo-firmware-host)
  pasillo_add_test(test_diagnostics_process
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_diagnostics_process.cpp
    LIBS pasillo::diagnostics pasillo_testkit_dds)
  target_compile_definitions(test_diagnostics_process PRIVATE
    PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
    PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
    PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
    PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>"
    PASILLO_XBEE_EMULATOR="$<TARGET_FILE:pasillo-xbee-emulator>"
    PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>"
    PASILLO_SIM="$<TARGET_FILE:pasillo-sim>"
    PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>")
  add_dependencies(test_diagnostics_process pasillo-laser pasillo-urg-emulator pasillo-filter
    pasillo-gateway pasillo-xbee-emulator pasillo-firmware-host pasillo-sim pasillo-navigator)
endif()
