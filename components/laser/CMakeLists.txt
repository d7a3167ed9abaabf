# pasillo-laser: the URG-04LX driver. The SCIP session and its serial link are
# libraries of their own so that they are tested without DDS.
add_library(pasillo_laser_session STATIC scip_session.cpp serial_link.cpp)
target_link_libraries(pasillo_laser_session PUBLIC pasillo::core pasillo_serial)
target_include_directories(pasillo_laser_session PUBLIC ${PROJECT_SOURCE_DIR})
pasillo_target_warnings(pasillo_laser_session)

find_package(CLI11 CONFIG REQUIRED)
add_library(pasillo_laser_node STATIC laser_node.cpp laser_diagnostics.cpp)
target_link_libraries(pasillo_laser_node PUBLIC pasillo_laser_session pasillo::dds pasillo::params
  pasillo::diagnostics)
pasillo_target_warnings(pasillo_laser_node)

add_executable(pasillo-laser main.cpp)
target_link_libraries(pasillo-laser PRIVATE pasillo_laser_node CLI11::CLI11)
pasillo_target_warnings(pasillo-laser)
