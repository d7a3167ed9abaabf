# `pasillo bag` (components/cli/bag): info, export, check and recover in process on
# recordings written as `pasillo record` writes them (generated CDR, ROS names).
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_bag_commands SOURCES test_bag_commands.cpp
  LIBS pasillo_cli_bag pasillo::dds nlohmann_json::nlohmann_json)
target_include_directories(test_bag_commands PRIVATE ${PROJECT_SOURCE_DIR})
