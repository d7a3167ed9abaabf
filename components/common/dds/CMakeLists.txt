# pasillo_dds: what every DDS component shares: the Node (participant from the
# XML profiles in deploy/profiles, typed writers and readers), the IDL <-> core
# conversions, SIGINT/SIGTERM shutdown and logging. (Configuration files are
# pasillo_config, components/common/config.)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)

add_library(pasillo_dds STATIC
  node.cpp
  participant_environment.cpp
  conversions.cpp
  link_conversions.cpp
  shutdown_signal.cpp
  logging.cpp)
add_library(pasillo::dds ALIAS pasillo_dds)
target_link_libraries(pasillo_dds PUBLIC pasillo::core pasillo::idl spdlog::spdlog yaml-cpp
  pasillo_yaml_section pasillo_config)
target_compile_definitions(pasillo_dds PRIVATE
  PASILLO_PROFILES_DIR="${PROJECT_SOURCE_DIR}/deploy/profiles")
pasillo_target_warnings(pasillo_dds)
