# pasillo_launch: launch files and the process supervisor behind `pasillo launch`.
find_package(yaml-cpp REQUIRED)
add_library(pasillo_launch STATIC launch_file.cpp supervisor.cpp shm_cleanup.cpp)
target_include_directories(pasillo_launch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_launch PUBLIC yaml-cpp pasillo_yaml_section)
pasillo_target_warnings(pasillo_launch)
pasillo_forbid_dependency(pasillo_launch fastrtps fastcdr pasillo_idl pasillo_dds)

# `pasillo launch`: the subcommand over the supervisor.
add_library(pasillo_cli_launch STATIC launch_command.cpp)
target_link_libraries(pasillo_cli_launch PUBLIC pasillo_launch)
pasillo_target_warnings(pasillo_cli_launch)
pasillo_forbid_dependency(pasillo_cli_launch fastrtps fastcdr pasillo_idl pasillo_dds)
