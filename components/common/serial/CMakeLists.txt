# pasillo_serial: termios serial ports (termios2 for non-standard rates, classic termios
# where it is missing) and pseudo-terminals.
add_library(pasillo_serial STATIC serial_port.cpp termios2.cpp termios_classic.cpp pseudo_terminal.cpp)
target_include_directories(pasillo_serial PUBLIC ${PROJECT_SOURCE_DIR})
# The rates it accepts are core's one list (core::scip::kUrgRateChoices).
target_link_libraries(pasillo_serial PUBLIC pasillo::core)
pasillo_target_warnings(pasillo_serial)
