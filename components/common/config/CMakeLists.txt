# pasillo_config: configuration files read through the parameter tables
# (core/common/params.hpp) with the strict YAML reader: the generic
# table-driven reader and the laser, filter and navigator files.
find_package(yaml-cpp REQUIRED)
add_library(pasillo_config STATIC param_reader.cpp config.cpp)
add_library(pasillo::config ALIAS pasillo_config)
target_include_directories(pasillo_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_config PUBLIC pasillo::core pasillo_yaml_section yaml-cpp
  pasillo_diagnostics_params pasillo_params_text)
pasillo_target_warnings(pasillo_config)
