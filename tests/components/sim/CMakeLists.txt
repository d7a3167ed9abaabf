# pasillo-sim: the scan source, the ePWM-to-vehicle coupling and the judge (unit), the
# real simulator flown by the real chain (component), and the flight demo's
# launch file under `pasillo launch`.
pasillo_add_test(test_sim_scan_source SOURCES test_sim_scan_source.cpp LIBS pasillo_sim_coupling)
pasillo_add_test(test_pwm_vehicle SOURCES test_pwm_vehicle.cpp LIBS pasillo_sim_coupling)
pasillo_add_test(test_flight_judge SOURCES test_flight_judge.cpp LIBS pasillo_sim_coupling)

set(sim_chain_programs pasillo-sim pasillo-laser pasillo-filter pasillo-navigator pasillo-gateway)
pasillo_add_test(test_sim_flight SOURCES test_sim_flight.cpp LIBS pasillo_testkit_dds)
target_compile_definitions(test_sim_flight PRIVATE
  PASILLO_SIM="$<TARGET_FILE:pasillo-sim>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>"
  PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>")
add_dependencies(test_sim_flight ${sim_chain_programs})

# The flight demo launches the viewer too: only where it is built.
if(TARGET pasillo-viewer)
  pasillo_add_test(test_flight_demo_launch SOURCES test_flight_demo_launch.cpp
    LIBS pasillo_testkit_dds)
  target_compile_definitions(test_flight_demo_launch PRIVATE
    PASILLO_CLI="$<TARGET_FILE:pasillo>"
    PASILLO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_flight_demo_launch pasillo ${sim_chain_programs} pasillo-viewer)
endif()

# pasillo-sim's live parameters through the real `pasillo param`.
pasillo_add_test(test_sim_params SOURCES test_sim_params.cpp LIBS pasillo_testkit_dds)
target_compile_definitions(test_sim_params PRIVATE
  PASILLO_SIM="$<TARGET_FILE:pasillo-sim>"
  PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_sim_params pasillo-sim pasillo)

# Issue 16: the flight demo with the Cortex-M4 image in qemu as the firmware.
find_program(PASILLO_QEMU_SYSTEM_ARM qemu-system-arm)
if(PASILLO_QEMU_SYSTEM_ARM AND TARGET firmware-m4)
  pasillo_add_test(test_flight_demo_qemu SOURCES test_flight_demo_qemu.cpp LIBS pasillo_testkit_dds)
  target_compile_definitions(test_flight_demo_qemu PRIVATE
    PASILLO_CLI="$<TARGET_FILE:pasillo>"
    PASILLO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    PASILLO_FIRMWARE_M4_DIR="${PASILLO_FIRMWARE_M4_DIR}")
  add_dependencies(test_flight_demo_qemu pasillo ${sim_chain_programs})
endif()
