# pasillo-navigator: rt/scan_filtered to rt/yaw_cmd and rt/nav_telemetry.
# The selection rules are a library of their own, tested without DDS.
add_library(pasillo_nav_selection STATIC selection.cpp)
target_link_libraries(pasillo_nav_selection PUBLIC pasillo::core)
target_include_directories(pasillo_nav_selection PUBLIC ${PROJECT_SOURCE_DIR})
pasillo_target_warnings(pasillo_nav_selection)

find_package(CLI11 CONFIG REQUIRED)
add_library(pasillo_navigator_node STATIC navigator_node.cpp)
target_link_libraries(pasillo_navigator_node PUBLIC pasillo::dds pasillo::params pasillo_nav_selection
  pasillo::diagnostics)
pasillo_target_warnings(pasillo_navigator_node)

add_executable(pasillo-navigator main.cpp)
target_link_libraries(pasillo-navigator PRIVATE pasillo_navigator_node CLI11::CLI11)
pasillo_target_warnings(pasillo-navigator)
