# `pasillo record`: DDS topics into MCAP files as received (raw CDR, .msg schemas from
# idl/, offered QoS), attached configuration files, split, disk floor, per-topic counts.
find_package(yaml-cpp REQUIRED)
add_library(pasillo_cli_record STATIC record_command.cpp recorder.cpp recording_files.cpp
                                      qos_yaml.cpp attached_files.cpp)
target_include_directories(pasillo_cli_record PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_record PUBLIC pasillo_cli_live pasillo_dds_raw pasillo_mcap
                                                pasillo_msg_definitions yaml-cpp CLI11::CLI11)
pasillo_target_warnings(pasillo_cli_record)
