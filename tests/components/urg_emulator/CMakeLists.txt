# The serial layer and the URG-04LX emulator (the real process, over a pty).
pasillo_add_test(test_urg_emulator SOURCES test_serial.cpp test_log_scan_source.cpp
  test_urg_emulator.cpp LIBS pasillo_serial pasillo_urg_emulator pasillo_scan_log pasillo_testkit)
target_compile_definitions(test_urg_emulator PRIVATE
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>")
add_dependencies(test_urg_emulator pasillo-urg-emulator)
