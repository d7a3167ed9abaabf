# `pasillo`: the host command line (offline SCIP decoding and navigation, and the live
# DDS tools: topic list/echo/hz/pub, laser commands, navigator selection).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(launch)
file(GLOB PASILLO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pasillo ${PASILLO_CLI_SOURCES})
target_link_libraries(pasillo PRIVATE pasillo::core pasillo::dds pasillo_scan_log CLI11::CLI11 pasillo_launch
                                      nlohmann_json::nlohmann_json pasillo_sim
                                      pasillo_config pasillo_gateway_link pasillo_firmware_app)
pasillo_target_warnings(pasillo)
