# `pasillo-xbee-emulator`: two virtual XBee radios on ptys joined by a lossy RF channel.
find_package(CLI11 CONFIG REQUIRED)
add_library(pasillo_xbee_emulator STATIC xbee_radio.cpp xbee_emulator.cpp)
target_link_libraries(pasillo_xbee_emulator PUBLIC pasillo::core pasillo_serial)
target_include_directories(pasillo_xbee_emulator PUBLIC ${PROJECT_SOURCE_DIR})
pasillo_target_warnings(pasillo_xbee_emulator)

add_executable(pasillo-xbee-emulator main.cpp)
target_link_libraries(pasillo-xbee-emulator PRIVATE pasillo_xbee_emulator CLI11::CLI11)
pasillo_target_warnings(pasillo-xbee-emulator)
