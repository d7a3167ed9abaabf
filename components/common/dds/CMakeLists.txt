# pasillo_dds: what every DDS component shares: the Node (participant from the
# XML profiles in deploy/profiles, typed writers and readers), the topic table, the IDL <-> core
# conversions, SIGINT/SIGTERM shutdown and logging. (Configuration files are
# pasillo_config, components/common/config.)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)

add_library(pasillo_dds STATIC
  node.cpp
  topics.cpp
  participant_environment.cpp
  participant_identity.cpp
  conversions.cpp
  shutdown_signal.cpp
  logging.cpp)
add_library(pasillo::dds ALIAS pasillo_dds)
target_link_libraries(pasillo_dds PUBLIC pasillo::core pasillo::idl spdlog::spdlog yaml-cpp
  pasillo_yaml_section pasillo_config)
target_compile_definitions(pasillo_dds PRIVATE
  PASILLO_PROFILES_DIR="${PROJECT_SOURCE_DIR}/deploy/profiles")
pasillo_target_warnings(pasillo_dds)

# The gateway's conversions between the topic types and the link session (core link
# messages, rt/link_status counters): the DDS-free link library below, the IDL types above.
add_library(pasillo_link_conversions STATIC link_conversions.cpp)
target_link_libraries(pasillo_link_conversions PUBLIC pasillo::core pasillo::idl pasillo_gateway_link)
pasillo_target_warnings(pasillo_link_conversions)

# The recorder's and player's DDS pieces: a type support that keeps samples as the
# serialised bytes received (raw_cdr_type), ROS 2 <-> DDS names (ros_names).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
add_library(pasillo_dds_raw STATIC raw_cdr_type.cpp ros_names.cpp)
target_include_directories(pasillo_dds_raw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_dds_raw PUBLIC fastrtps fastcdr)
pasillo_target_warnings(pasillo_dds_raw)

# Recorded messages (docs/RECORDING.md) back as generated messages: topic and schema
# names, the topic table's type of a schema, the recorded CDR bytes deserialised. The
# one copy for `pasillo nav offline|replay`, `bag export`, `play` and `pasillo-viewer
# --bag`; the generated types and the MCAP codec, no participant.
add_library(pasillo_recorded_message STATIC recorded_message.cpp)
target_include_directories(pasillo_recorded_message PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_recorded_message PUBLIC pasillo::idl pasillo_mcap)
pasillo_target_warnings(pasillo_recorded_message)
pasillo_forbid_dependency(pasillo_recorded_message pasillo_dds)
