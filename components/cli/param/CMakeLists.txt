# `pasillo param`: a running node's parameters over DDS (ParamClient).
add_library(pasillo_cli_param STATIC param_command.cpp)
target_include_directories(pasillo_cli_param PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_param PUBLIC pasillo_cli_live pasillo::params CLI11::CLI11)
pasillo_target_warnings(pasillo_cli_param)
