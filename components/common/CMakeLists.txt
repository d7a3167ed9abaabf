# Host-side helpers shared by the processes: recorded scan logs, link key files,
# strict YAML sections.
find_package(ZLIB REQUIRED)
add_library(pasillo_scan_log STATIC scan_log.cpp)
target_link_libraries(pasillo_scan_log PUBLIC pasillo::core PRIVATE ZLIB::ZLIB)
pasillo_target_warnings(pasillo_scan_log)
# The link signing key file (pasillo-gateway and pasillo-firmware-host).
add_library(pasillo_link_key_file STATIC link_key_file.cpp)
target_include_directories(pasillo_link_key_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_link_key_file PUBLIC pasillo::core)
pasillo_target_warnings(pasillo_link_key_file)
# Strict YAML configuration reading (every loader).
find_package(yaml-cpp REQUIRED)
add_library(pasillo_yaml_section STATIC yaml_section.cpp)
target_include_directories(pasillo_yaml_section PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_yaml_section PUBLIC yaml-cpp)
pasillo_target_warnings(pasillo_yaml_section)
add_subdirectory(serial)
add_subdirectory(config)
add_subdirectory(mcap)
add_subdirectory(dds)
add_subdirectory(params)
add_subdirectory(diagnostics)
