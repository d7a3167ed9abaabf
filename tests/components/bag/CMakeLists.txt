# `pasillo bag` (components/cli/bag): info, export, check and recover in process on
# recordings written as `pasillo record` writes them (generated CDR, ROS names).
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_bag_commands SOURCES test_bag_commands.cpp
  LIBS pasillo_cli_bag pasillo::dds nlohmann_json::nlohmann_json)
target_include_directories(test_bag_commands PRIVATE ${PROJECT_SOURCE_DIR})

# A long flight for the streaming measurements (docs/PERFORMANCE.md).
add_executable(bag_write_flight bag_write_flight.cpp)
target_include_directories(bag_write_flight PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bag_write_flight PRIVATE pasillo_mcap pasillo::dds)
pasillo_target_warnings(bag_write_flight)

# The real `pasillo bag` process: exit statuses and one-line errors.
pasillo_add_test(test_bag_cli SOURCES test_bag_cli.cpp LIBS pasillo_mcap pasillo::dds pasillo_testkit)
target_include_directories(test_bag_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_bag_cli PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_bag_cli pasillo)

# kill -9: a writer killed mid-flight, then check and recover.
add_executable(bag_write_until_killed bag_write_until_killed.cpp)
target_include_directories(bag_write_until_killed PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bag_write_until_killed PRIVATE pasillo_mcap pasillo::dds)
pasillo_target_warnings(bag_write_until_killed)
pasillo_add_test(test_bag_kill SOURCES test_bag_kill.cpp
  LIBS pasillo_cli_bag pasillo_testkit pasillo::dds nlohmann_json::nlohmann_json)
target_include_directories(test_bag_kill PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_bag_kill PRIVATE
  BAG_WRITE_UNTIL_KILLED="$<TARGET_FILE:bag_write_until_killed>")
add_dependencies(test_bag_kill bag_write_until_killed)
