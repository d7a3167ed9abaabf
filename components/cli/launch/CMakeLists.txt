# pasillo_launch: launch files and the process supervisor behind `pasillo launch`.
find_package(yaml-cpp REQUIRED)
add_library(pasillo_launch STATIC launch_file.cpp supervisor.cpp shm_cleanup.cpp)
target_include_directories(pasillo_launch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_launch PUBLIC yaml-cpp pasillo_yaml_section)
pasillo_target_warnings(pasillo_launch)
