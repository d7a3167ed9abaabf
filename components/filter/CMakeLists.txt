# pasillo-filter: the median filter process (rt/scan -> rt/scan_filtered).
find_package(CLI11 CONFIG REQUIRED)
add_library(pasillo_filter_node STATIC filter_node.cpp)
target_link_libraries(pasillo_filter_node PUBLIC pasillo::dds pasillo::params pasillo::diagnostics)
pasillo_target_warnings(pasillo_filter_node)

add_executable(pasillo-filter main.cpp)
target_link_libraries(pasillo-filter PRIVATE pasillo_filter_node CLI11::CLI11)
pasillo_target_warnings(pasillo-filter)
